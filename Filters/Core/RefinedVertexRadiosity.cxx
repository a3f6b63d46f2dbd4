#include "RefinedVertexRadiosity.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace fcr
{
namespace
{
/// Identifies a new point: on a shared edge by the coarse points at its ends and the weight of
/// the second; inside a face (or on an edge kept apart) by the face and two of its weights.
/// The weights are exact dyadic fractions, so equal points have equal keys.
using PointKey = std::tuple<Index, Index, float, float>;

double CornerAngle(const Vector3& at, const Vector3& a, const Vector3& b)
{
  const Vector3 u = a - at, v = b - at;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// Where w lies on the segment from p to q, as a fraction of the way.
double EdgeParameter(const std::array<float, 3>& p, const std::array<float, 3>& q, const std::array<float, 3>& w)
{
  int c = 0;
  for (int k = 1; k < 3; ++k)
  {
    c = std::abs(q[k] - p[k]) > std::abs(q[c] - p[c]) ? k : c;
  }
  return (double(w[c]) - double(p[c])) / (double(q[c]) - double(p[c]));
}

std::string PieceName(std::size_t i, Index face)
{
  return "refined piece " + std::to_string(i) + " (of face " + std::to_string(face) + ")";
}
} // namespace

RefinedMesh BuildRefinedMesh(const TriangleMesh& mesh, const VertexRadiosityResult& coarse,
  const std::vector<RefinedPiece>& pieces, const VertexRadiositySettings& settings)
{
  const Index faces = mesh.FaceCount();
  if (static_cast<Index>(coarse.Triangles.size()) != faces)
  {
    throw std::invalid_argument("the vertex radiosity belongs to another mesh");
  }
  // Pieces by face, checked: inside the face, and tiling it (areas summing to the face's).
  std::vector<std::vector<std::size_t>> byFace(faces);
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const RefinedPiece& piece = pieces[i];
    if (piece.Face < 0 || piece.Face >= faces)
    {
      throw std::invalid_argument(PieceName(i, piece.Face) + " names a face the mesh does not have");
    }
    for (const auto& w : piece.Barycentric)
    {
      const bool inside = std::all_of(w.begin(), w.end(), [](float x) { return x >= 0.0f && x <= 1.0f; });
      if (!inside || std::abs(w[0] + w[1] + w[2] - 1.0f) > 1e-5f)
      {
        throw std::invalid_argument(PieceName(i, piece.Face) + " has a corner outside its face");
      }
    }
    byFace[piece.Face].push_back(i);
  }
  auto areaFraction = [](const RefinedPiece& p) {
    const auto& c = p.Barycentric;
    // In the (w0, w1) plane the whole face has determinant 1.
    return std::abs(double(c[1][0] - c[0][0]) * double(c[2][1] - c[0][1]) -
      double(c[2][0] - c[0][0]) * double(c[1][1] - c[0][1]));
  };
  for (Index f = 0; f < faces; ++f)
  {
    double covered = 0.0;
    for (std::size_t i : byFace[f])
    {
      covered += areaFraction(pieces[i]);
    }
    if (!byFace[f].empty() && std::abs(covered - 1.0) > 1e-4)
    {
      throw std::invalid_argument(
        "the refined pieces of face " + std::to_string(f) + " cover " + std::to_string(covered) + " of it, not all");
    }
  }

  RefinedMesh out;
  const Index coarsePoints = static_cast<Index>(coarse.PointSource.size());
  out.Points.reserve(coarsePoints);
  for (Index p = 0; p < coarsePoints; ++p)
  {
    out.Points.push_back(mesh.Points[coarse.PointSource[p]]);
  }
  out.Radiosity = coarse.Radiosity;
  out.CoarsePointCount = coarsePoints;
  out.CoarsePoint.resize(coarsePoints);
  for (Index p = 0; p < coarsePoints; ++p)
  {
    out.CoarsePoint[p] = p;
  }

  // Two faces are joined along an edge when the coarse result gives both the same points at
  // both ends: count the faces using each coarse edge.
  std::map<std::pair<Index, Index>, int> edgeUse;
  for (Index f = 0; f < faces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = coarse.Triangles[f][k], b = coarse.Triangles[f][(k + 1) % 3];
      ++edgeUse[{ std::min(a, b), std::max(a, b) }];
    }
  }

  // Faces meet along an edge whenever its ends are at the same places, even when the input
  // gives each face its own points (as the published Cornell box does): edges are named by the
  // first input point at each end's position.
  std::vector<Index> place(mesh.Points.size());
  {
    std::map<std::array<double, 3>, Index> first;
    for (std::size_t p = 0; p < mesh.Points.size(); ++p)
    {
      const Vector3& x = mesh.Points[p];
      place[p] = first.emplace(std::array<double, 3>{ x[0], x[1], x[2] }, static_cast<Index>(p)).first->second;
    }
  }

  std::map<PointKey, Index> known;
  std::vector<double> weightSum(coarsePoints, 0.0);
  std::vector<Vector3> valueSum(coarsePoints, Vector3::Zero());
  // Where new points lie, to find them on the edges of coarser neighbours: per input edge (by
  // its input point ids, low first) the parameters from its low end; per face its inner points.
  std::map<std::pair<Index, Index>, std::set<float>> edgePoints;
  std::vector<std::set<std::pair<float, float>>> innerPoints(faces);
  auto newPoint = [&](const PointKey& key, const Vector3& position, Index f, const std::array<float, 3>& w) {
    const auto found = known.emplace(key, static_cast<Index>(out.Points.size()));
    if (found.second)
    {
      out.Points.push_back(position);
      out.Radiosity.push_back(Vector3::Zero());
      out.CoarsePoint.push_back(-1);
      out.NewPointFace.push_back(f);
      out.NewPointWeights.push_back(w);
      weightSum.push_back(0.0);
      valueSum.push_back(Vector3::Zero());
    }
    return found.first->second;
  };
  auto pointOf = [&](Index f, const std::array<float, 3>& w) -> Index {
    const Triangle& coarseCorners = coarse.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (w[k] == 1.0f)
      {
        return coarseCorners[k];
      }
    }
    const Triangle& t = mesh.Triangles[f];
    const int zero = w[0] == 0.0f ? 0 : (w[1] == 0.0f ? 1 : (w[2] == 0.0f ? 2 : -1));
    if (zero < 0)
    {
      innerPoints[f].insert({ w[1], w[2] });
      return newPoint(PointKey{ -1 - f, 0, w[1], w[2] },
        double(w[0]) * mesh.Points[t[0]] + double(w[1]) * mesh.Points[t[1]] + double(w[2]) * mesh.Points[t[2]], f, w);
    }
    // On the edge between corners i and j, i the one at the lower place.
    int i = (zero + 1) % 3, j = (zero + 2) % 3;
    if (place[t[i]] > place[t[j]])
    {
      std::swap(i, j);
    }
    edgePoints[{ place[t[i]], place[t[j]] }].insert(w[j]);
    const Vector3 position =
      (1.0 - double(w[j])) * mesh.Points[place[t[i]]] + double(w[j]) * mesh.Points[place[t[j]]];
    // Shared with the neighbour when exactly two faces join there (same coarse points).
    const Index a = std::min(coarseCorners[i], coarseCorners[j]), b = std::max(coarseCorners[i], coarseCorners[j]);
    if (edgeUse[{ a, b }] == 2)
    {
      return newPoint(PointKey{ a, b, coarseCorners[i] == a ? w[j] : w[i], -1.0f }, position, f, w);
    }
    return newPoint(PointKey{ -1 - f, 0, w[1], w[2] }, position, f, w);
  };

  // First the pieces' corners and their weighted means; whole faces keep their triangles.
  struct Cell
  {
    Index Face;
    Index Piece;
    std::array<std::array<float, 3>, 3> Barycentric;
    Triangle Points;
  };
  const std::array<std::array<float, 3>, 3> wholeFace{ { { 1.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, { 0.0f, 0.0f, 1.0f } } };
  std::vector<Cell> cells;
  for (Index f = 0; f < faces; ++f)
  {
    if (byFace[f].empty())
    {
      cells.push_back({ f, -1, wholeFace, coarse.Triangles[f] });
      continue;
    }
    for (std::size_t i : byFace[f])
    {
      const RefinedPiece& piece = pieces[i];
      Cell cell{ f, static_cast<Index>(i), piece.Barycentric, {} };
      for (int k = 0; k < 3; ++k)
      {
        cell.Points[k] = pointOf(f, piece.Barycentric[k]);
      }
      const double area = areaFraction(piece);
      for (int k = 0; k < 3; ++k)
      {
        const Index p = cell.Points[k];
        if (out.CoarsePoint[p] >= 0)
        {
          continue;
        }
        const double weight = settings.Weighting == VertexWeighting::Area
          ? area
          : CornerAngle(out.Points[p], out.Points[cell.Points[(k + 1) % 3]], out.Points[cell.Points[(k + 2) % 3]]);
        weightSum[p] += weight;
        valueSum[p] += weight * piece.Radiosity;
      }
      cells.push_back(cell);
    }
  }
  for (std::size_t p = coarsePoints; p < out.Points.size(); ++p)
  {
    out.Radiosity[p] = weightSum[p] > 0.0 ? Vector3(valueSum[p] / weightSum[p]) : Vector3::Zero();
  }

  // Then no T-junctions: a point of a finer neighbour on a cell's edge becomes a corner of the
  // cell too (otherwise the renderer leaves hairline cracks there). Points the cell's face did
  // not have yet take the value linear along the edge, as the edge was drawn before.
  const std::size_t piecePoints = out.Points.size();
  auto lerpValue = [&](Index made, Index p, Index q, double s) {
    if (static_cast<std::size_t>(made) >= piecePoints && weightSum[made] == 0.0)
    {
      out.Radiosity[made] = (1.0 - s) * out.Radiosity[p] + s * out.Radiosity[q];
    }
  };
  for (const Cell& cell : cells)
  {
    const Index f = cell.Face;
    const Triangle& t = mesh.Triangles[f];
    std::vector<Index> ring;
    int edgesWithPoints = 0, lastEdge = -1;
    for (int k = 0; k < 3; ++k)
    {
      const std::array<float, 3>& p = cell.Barycentric[k];
      const std::array<float, 3>& q = cell.Barycentric[(k + 1) % 3];
      ring.push_back(cell.Points[k]);
      std::vector<std::array<float, 3>> between; // in order from p to q
      int zero = -1;
      for (int z = 0; z < 3; ++z)
      {
        zero = (p[z] == 0.0f && q[z] == 0.0f) ? z : zero;
      }
      if (zero >= 0)
      {
        int i = (zero + 1) % 3, j = (zero + 2) % 3;
        if (place[t[i]] > place[t[j]])
        {
          std::swap(i, j);
        }
        const auto found = edgePoints.find({ place[t[i]], place[t[j]] });
        if (found != edgePoints.end())
        {
          const float from = std::min(p[j], q[j]), to = std::max(p[j], q[j]);
          for (auto it = found->second.upper_bound(from); it != found->second.end() && *it < to; ++it)
          {
            std::array<float, 3> w{};
            w[i] = 1.0f - *it;
            w[j] = *it;
            between.push_back(w);
          }
          if (p[j] > q[j])
          {
            std::reverse(between.begin(), between.end());
          }
        }
      }
      else
      {
        // Inside the face, a finer neighbour's points are midpoints of midpoints.
        std::function<void(const std::array<float, 3>&, const std::array<float, 3>&)> split =
          [&](const std::array<float, 3>& a, const std::array<float, 3>& b) {
            const std::array<float, 3> m{ 0.5f * (a[0] + b[0]), 0.5f * (a[1] + b[1]), 0.5f * (a[2] + b[2]) };
            if (innerPoints[f].count({ m[1], m[2] }) == 0)
            {
              return;
            }
            split(a, m);
            between.push_back(m);
            split(m, b);
          };
        split(p, q);
      }
      for (const std::array<float, 3>& w : between)
      {
        const Index made = pointOf(f, w);
        lerpValue(made, cell.Points[k], cell.Points[(k + 1) % 3], EdgeParameter(p, q, w));
        ring.push_back(made);
      }
      if (!between.empty())
      {
        ++edgesWithPoints;
        lastEdge = k;
      }
    }
    auto emit = [&](Index a, Index b, Index c) {
      out.Triangles.push_back({ a, b, c });
      out.TriangleFace.push_back(f);
      out.TrianglePiece.push_back(cell.Piece);
    };
    if (edgesWithPoints == 0)
    {
      emit(cell.Points[0], cell.Points[1], cell.Points[2]);
      continue;
    }
    if (edgesWithPoints == 1)
    {
      // Fan from the corner opposite the split edge.
      const Index apex = cell.Points[(lastEdge + 2) % 3];
      const auto at = std::find(ring.begin(), ring.end(), apex);
      std::rotate(ring.begin(), at, ring.end());
      for (std::size_t r = 1; r + 1 < ring.size(); ++r)
      {
        emit(ring[0], ring[r], ring[r + 1]);
      }
      continue;
    }
    // Fan from a new centre point, valued as the corners' mean (the plane through them).
    std::array<float, 3> centre{};
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        centre[c] += cell.Barycentric[k][c] / 3.0f;
      }
    }
    const Vector3 position = (out.Points[cell.Points[0]] + out.Points[cell.Points[1]] + out.Points[cell.Points[2]]) / 3.0;
    const Index middle = newPoint(PointKey{ -1 - f, 1 + static_cast<Index>(out.Triangles.size()), centre[1], centre[2] },
      position, f, centre);
    out.Radiosity[middle] =
      (out.Radiosity[cell.Points[0]] + out.Radiosity[cell.Points[1]] + out.Radiosity[cell.Points[2]]) / 3.0;
    for (std::size_t r = 0; r < ring.size(); ++r)
    {
      emit(middle, ring[r], ring[(r + 1) % ring.size()]);
    }
  }
  return out;
}

} // namespace fcr
