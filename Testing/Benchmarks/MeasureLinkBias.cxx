// MeasureLinkBias: where an emitting object's light goes missing (Documentation/solver.md,
// "Energy balance of emitting closed objects in a black room"). The object of the GoogleTest
// EnergyBalanceOfAnEmittingObjectInABlackRoom emits evenly in a black room; after the solve,
// every kept link from the object is estimated twice: from its own samples and pairing (the
// form factor it carries, in the Scalar form) and from --pairs fresh, shuffled sample pairs of
// its two elements (independent of the refinement's decisions). Summed as A_r F over the links
// of each kind and divided by the object's area, the independent sums are where the object's
// light lands (87.5% on the walls and 12.5% on itself for the torus, as Monte Carlo rays say).
//
//   MeasureLinkBias [--object torus|sphere] [--epsilon 1e-4] [--pairs 256]
//
// Exits with 1 when the independent sums miss 100% of the emitted light by more than 2% (the room
// is closed), which is what its smoke run in ctest checks.

#include "MeshFixtures.h"
#include "SolverFixtures.h"

#include "LinkEstimator.h"
#include "PointTriangleFormFactor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{

using namespace fcr;
using namespace fcr::fixtures;

constexpr double Pi = 3.14159265358979323846;

struct Sums
{
  long Links = 0;
  double Carried = 0.0, Independent = 0.0; // A_r F
  long ZeroLinks = 0;                       // links that carry nothing
  double ZeroIndependent = 0.0;             // what the independent pairs find on those
  double PartlyCarried = 0.0, PartlyIndependent = 0.0; // links whose pairs were partly blocked
};

const char* KindName(const TransportElement& e)
{
  return e.IsCluster() ? "cluster" : e.Kind == ElementKind::Face ? "face" : "sub-face";
}

} // namespace

int main(int argc, char** argv)
{
  std::string object = "torus";
  double epsilon = 1e-4;
  int pairs = 256;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--object"))
    {
      object = argv[i + 1];
    }
    else if (!std::strcmp(argv[i], "--epsilon"))
    {
      epsilon = std::atof(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--pairs"))
    {
      pairs = std::max(16, std::atoi(argv[i + 1]));
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--object torus|sphere] [--epsilon 1e-4] [--pairs 256]\n", argv[0]);
      return 2;
    }
  }
  if (object != "torus" && object != "sphere")
  {
    std::fprintf(stderr, "--object must be torus or sphere, not %s\n", object.c_str());
    return 2;
  }

  // The scene of EnergyBalanceOfAnEmittingObjectInABlackRoom.
  Index walls = 0;
  SolvedScene scene = EmittingObjectInABlackRoom(object == "torus" ? BumpyTorus(70) : IcoSphere(4, 0.8), walls);
  const RadiositySettings settings = WithEpsilon(epsilon);
  const RadiositySolver& solver = scene.Solve(settings);
  const RadiosityStatistics& statistics = solver.Statistics();
  const TransportElements& elements = solver.Elements();
  // The same samples and pairing as the solve's estimator, in the Scalar form: the form factor.
  const LinkEstimator carried(elements, *scene.Rays, settings.SamplesPerLink, TransferMode::Scalar, settings.Seed);
  auto onObject = [&](Index e) { return elements.SampleFaces(e)[0] >= walls; };

  std::vector<Vector3> x(pairs), nx(pairs), y(pairs), ny(pairs);
  std::vector<int> shuffle(pairs);
  std::mt19937_64 random(7);
  std::uint64_t seed = 12345;
  // The independent estimate of the form factor from `receiver` to `source`: fresh samples of
  // both, shuffled pairs, the estimator's kernels (the point-to-triangle form factor where one
  // end is flat), rays for visibility.
  auto independent = [&](Index receiver, Index source) {
    elements.Sample(receiver, pairs, seed++, x.data(), nx.data());
    elements.Sample(source, pairs, seed++, y.data(), ny.data());
    for (int k = 0; k < pairs; ++k)
    {
      shuffle[k] = k;
    }
    std::shuffle(shuffle.begin(), shuffle.end(), random);
    const TransportElement& r = elements[receiver];
    const TransportElement& s = elements[source];
    const bool flatSource = !s.IsCluster(), flatReceiver = !flatSource && !r.IsCluster() && receiver != source;
    std::array<Vector3, 3> flat;
    Vector3 flatNormal = Vector3::Zero();
    double flatArea = 1.0;
    if (flatSource || flatReceiver)
    {
      const Index e = flatSource ? source : receiver;
      flat = elements.Corners(e);
      flatNormal = elements[e].Side * elements.FaceNormal(elements[e].Node);
      flatArea = elements[e].Area;
    }
    double sum = 0.0;
    for (int k = 0; k < pairs; ++k)
    {
      const Vector3& p = x[k];
      const Vector3& q = y[shuffle[k]];
      const Vector3& nq = ny[shuffle[k]];
      double kernel = 0.0;
      if (flatSource || flatReceiver)
      {
        const Vector3& point = flatSource ? p : q;
        const Vector3& normal = flatSource ? nx[k] : nq;
        if ((point - flat[0]).dot(flatNormal) > 0.0)
        {
          kernel = PointTriangleFormFactor(point, normal, flat[0], flat[1], flat[2]) / flatArea;
        }
      }
      else
      {
        const Vector3 d = q - p;
        const double r2 = d.squaredNorm();
        if (r2 > 0.0)
        {
          const Vector3 w = d / std::sqrt(r2);
          const double cosR = nx[k].dot(w), cosS = -nq.dot(w);
          kernel = cosR > 0.0 && cosS > 0.0 ? cosR * cosS / (Pi * r2) : 0.0;
        }
      }
      if (kernel > 0.0 && scene.Rays->Occluded(p, q))
      {
        kernel = 0.0;
      }
      sum += kernel;
    }
    return s.Area * sum / pairs;
  };

  std::map<std::string, Sums> sums;
  for (Index r = 0; r < elements.Count(); ++r)
  {
    const TransportElement& receiver = elements[r];
    for (const TransportLink& link : receiver.Links)
    {
      if (!onObject(link.Source))
      {
        continue; // light from the black walls: nothing
      }
      const TransportElement& source = elements[link.Source];
      const std::string kind = std::string(onObject(r) ? "object " : "wall ") + KindName(receiver) + " <- object " +
        KindName(source);
      const LinkEstimate estimate = carried.Estimate(r, link.Source);
      const double f = estimate.Empty ? 0.0 : estimate.Link.Transport[0];
      const double g = independent(r, link.Source);
      Sums& s = sums[kind];
      ++s.Links;
      s.Carried += receiver.Area * f;
      s.Independent += receiver.Area * g;
      if (f == 0.0)
      {
        ++s.ZeroLinks;
        s.ZeroIndependent += receiver.Area * g;
      }
      if (!estimate.Empty && estimate.Link.PartlyOccluded)
      {
        s.PartlyCarried += receiver.Area * f;
        s.PartlyIndependent += receiver.Area * g;
      }
    }
    if (receiver.SelfLinkOpen && receiver.Kind == ElementKind::FaceCluster && onObject(r))
    {
      Sums& s = sums["object cluster, open self links"];
      ++s.Links;
      s.Carried += receiver.SelfTransfer;
      s.Independent += receiver.Area * independent(r, r);
    }
  }

  double objectArea = 0.0;
  for (Index f = walls; f < scene.Mesh.FaceCount(); ++f)
  {
    objectArea += scene.Mesh.Area(f);
  }
  std::printf("emitting %s in a black room (%lld faces), Epsilon %g: (absorbed - emitted) / emitted %+.2f%%, "
              "%lld links\n",
    object.c_str(), static_cast<long long>(scene.Mesh.FaceCount() - walls), epsilon,
    100.0 * (statistics.AbsorbedPower - statistics.EmittedPower) / statistics.EmittedPower,
    static_cast<long long>(statistics.Links));
  std::printf("A_r F over the kept links from the object, in %% of its area: carried (its own samples) against "
              "%d independent pairs\n\n",
    pairs);
  std::printf("| links | count | carried | independent | ratio | carrying nothing: count, independent | partly "
              "occluded: carried, independent |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  double carriedTotal = 0.0, independentTotal = 0.0;
  for (const auto& [kind, s] : sums)
  {
    carriedTotal += s.Carried;
    independentTotal += s.Independent;
    std::printf("| %s | %ld | %.2f%% | %.2f%% | %.3f | %ld, %.2f%% | %.2f%%, %.2f%% |\n", kind.c_str(), s.Links,
      100.0 * s.Carried / objectArea, 100.0 * s.Independent / objectArea,
      s.Independent > 0.0 ? s.Carried / s.Independent : 0.0, s.ZeroLinks, 100.0 * s.ZeroIndependent / objectArea,
      100.0 * s.PartlyCarried / objectArea, 100.0 * s.PartlyIndependent / objectArea);
  }
  std::printf("| all | | %.2f%% | %.2f%% | %.3f | | |\n", 100.0 * carriedTotal / objectArea,
    100.0 * independentTotal / objectArea, carriedTotal / independentTotal);
  // The room is closed: the independent pairs must find (nearly) all the object's light, or
  // the measurement itself is wrong (99.6% for the torus, 99.8% for the sphere, measured).
  if (std::abs(independentTotal / objectArea - 1.0) > 0.02)
  {
    std::fprintf(stderr, "the independent estimate finds %.2f%% of the emitted light, not 100%% within 2%%\n",
      100.0 * independentTotal / objectArea);
    return 1;
  }
  return 0;
}
