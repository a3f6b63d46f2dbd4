#include "vtkMuseumScene.h"

#include "vtkPolyDataTriangles.h"

#include "MuseumScene.h"

#include "vtkBox.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImplicitBoolean.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>

// Data/bunny.vtp, compiled in by Utilities/embed_scene_data.py.
extern const unsigned char fcrBunnyVtp[];
extern const std::size_t fcrBunnyVtp_size;

namespace vtkMuseumScene
{
namespace
{
using namespace fcr::MuseumLayout;

/// Rounded edges of the podium: the contour of the boxes' distance at this offset.
constexpr double Rounding = 0.04;
/// Samples of the podium's implicit function at most; above, the contour is subdivided instead.
constexpr double MaximumSamples = 2.5e6;
/// The sampled volume reaches this far below the floor, so the podium's open bottom is hidden.
constexpr double BelowFloor = 0.03;

/// The podium's triangles for a sample spacing.
vtkSmartPointer<vtkPolyData> ContourPodium(vtkImplicitBoolean* podium, const double bounds[6], double spacing)
{
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(podium);
  sample->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  int dimensions[3];
  for (int k = 0; k < 3; ++k)
  {
    dimensions[k] = std::max(4, static_cast<int>(std::ceil((bounds[2 * k + 1] - bounds[2 * k]) / spacing)) + 1);
  }
  sample->SetSampleDimensions(dimensions);
  sample->ComputeNormalsOff();
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, Rounding);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> result = contour->GetOutput();
  return result;
}

/// The podium with about `faces` triangles: the union of two boxes' signed distances, contoured
/// at `Rounding` (a box with rounded edges), open at the bottom below the floor.
bool Podium(double faces, fcr::TriangleMesh& mesh, std::string& problem)
{
  vtkNew<vtkImplicitBoolean> podium;
  podium->SetOperationTypeToUnion();
  double bounds[6] = { 1e30, -1e30, -BelowFloor, -1e30, 1e30, -1e30 };
  for (const Block& tier : PodiumTiers)
  {
    vtkNew<vtkBox> box;
    double b[6];
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = tier.Centre[k] - (tier.Half[k] - Rounding);
      b[2 * k + 1] = tier.Centre[k] + (tier.Half[k] - Rounding);
      if (k != 1)
      {
        bounds[2 * k] = std::min(bounds[2 * k], tier.Centre[k] - tier.Half[k]);
      }
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], tier.Centre[k] + tier.Half[k]);
    }
    box->SetBounds(b);
    podium->AddFunction(box);
  }
  for (int k = 0; k < 3; ++k)
  {
    const double margin = 0.05;
    bounds[2 * k] -= k == 1 ? 0.0 : margin;
    bounds[2 * k + 1] += margin;
  }
  const double volume = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (bounds[5] - bounds[4]);
  // Faces grow as 1 / spacing^2: calibrate on a coarse contour, then sample at the spacing the
  // budget asks for, finer only up to MaximumSamples (then split the contour's triangles in four).
  const double coarseSpacing = 0.05;
  const vtkIdType coarseFaces = ContourPodium(podium, bounds, coarseSpacing)->GetNumberOfCells();
  if (coarseFaces == 0)
  {
    problem = "the podium's contour is empty";
    return false;
  }
  int subdivisions = 0;
  double contourFaces = faces;
  auto spacingFor = [&](double f) { return coarseSpacing * std::sqrt(coarseFaces / std::max(f, 1.0)); };
  while (volume / std::pow(spacingFor(contourFaces), 3) > MaximumSamples)
  {
    ++subdivisions;
    contourFaces /= 4.0;
  }
  vtkSmartPointer<vtkPolyData> contour = ContourPodium(podium, bounds, spacingFor(contourFaces));
  if (subdivisions > 0)
  {
    vtkNew<vtkLinearSubdivisionFilter> subdivide;
    subdivide->SetInputData(contour);
    subdivide->SetNumberOfSubdivisions(subdivisions);
    subdivide->Update();
    contour = subdivide->GetOutput();
  }
  if (!vtkPolyDataTriangles::ToTriangleMesh(contour, mesh, problem))
  {
    return false;
  }
  // Flying edges winds its triangles by the field's gradient; make the normals point outwards
  // (away from the podium's axis) whatever that convention is.
  const fcr::Vector3 axis(PodiumTiers[0].Centre[0], 0.0, PodiumTiers[0].Centre[2]);
  double outward = 0.0;
  for (fcr::Index f = 0; f < mesh.FaceCount(); ++f)
  {
    const auto& t = mesh.Triangles[f];
    fcr::Vector3 centre = (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]]) / 3.0 - axis;
    centre[1] = 0.0;
    outward += mesh.DoubleAreaNormal(f).dot(centre);
  }
  if (outward < 0.0)
  {
    for (auto& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  return true;
}

/// A bunny with about `faces` triangles: Loop-subdivided while that stays within the budget,
/// decimated below the scan's own count.
bool SizedBunny(double faces, fcr::TriangleMesh& mesh, std::string& problem)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(reinterpret_cast<const char*>(fcrBunnyVtp), fcrBunnyVtp_size));
  reader->Update();
  vtkSmartPointer<vtkPolyData> bunny = reader->GetOutput();
  const double scanFaces = static_cast<double>(bunny->GetNumberOfCells());
  if (scanFaces == 0)
  {
    problem = "the compiled-in bunny could not be read";
    return false;
  }
  if (faces < scanFaces)
  {
    vtkNew<vtkQuadricDecimation> reduce;
    reduce->SetInputData(bunny);
    reduce->SetTargetReduction(std::clamp(1.0 - faces / scanFaces, 0.0, 0.95));
    reduce->VolumePreservationOn();
    reduce->Update();
    bunny = reduce->GetOutput();
  }
  else
  {
    int levels = 0;
    while (scanFaces * std::pow(4.0, levels + 1) <= faces)
    {
      ++levels;
    }
    if (levels > 0)
    {
      vtkNew<vtkLoopSubdivisionFilter> subdivide;
      subdivide->SetInputData(bunny);
      subdivide->SetNumberOfSubdivisions(levels);
      subdivide->Update();
      bunny = subdivide->GetOutput();
    }
  }
  return vtkPolyDataTriangles::ToTriangleMesh(bunny, mesh, problem);
}

/// Scales `bunny` to `statue.Height`, turns it about y and stands its lowest point on the base.
void Place(fcr::TriangleMesh& bunny, const Statue& statue)
{
  fcr::Vector3 low = bunny.Points[0], high = bunny.Points[0];
  for (const auto& p : bunny.Points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const double scale = statue.Height / (high[1] - low[1]);
  const fcr::Vector3 foot(0.5 * (low[0] + high[0]), low[1], 0.5 * (low[2] + high[2]));
  const Eigen::Matrix3d turn =
    Eigen::AngleAxisd(statue.YawDegrees * 3.14159265358979323846 / 180.0, fcr::Vector3::UnitY()).toRotationMatrix();
  const fcr::Vector3 base(statue.Base[0], statue.Base[1], statue.Base[2]);
  for (auto& p : bunny.Points)
  {
    p = base + scale * (turn * (p - foot));
  }
}
}

bool Make(double targetFaces, fcr::SceneMesh& scene, const std::function<void(double)>& progress, std::string& problem)
{
  scene = fcr::MakeMuseumRoom(ShellShare * targetFaces, LightShare * targetFaces);
  progress(0.05);
  fcr::TriangleMesh podium;
  if (!Podium(PodiumShare * targetFaces, podium, problem))
  {
    return false;
  }
  fcr::Material stone;
  std::copy(PodiumReflectance, PodiumReflectance + 3, stone.Reflectance.begin());
  scene.Append(podium, stone, "podium");
  progress(0.6);
  for (const Statue& statue : Bunnies)
  {
    fcr::TriangleMesh bunny;
    if (!SizedBunny(0.5 * BunnyShare * targetFaces, bunny, problem))
    {
      return false;
    }
    Place(bunny, statue);
    fcr::Material material;
    std::copy(statue.Reflectance, statue.Reflectance + 3, material.Reflectance.begin());
    scene.Append(bunny, material, statue.Part);
  }
  progress(0.85);
  fcr::AddStoneFloor(scene, std::max(2.0, targetFaces - static_cast<double>(scene.FaceCount())));
  progress(1.0);
  return true;
}
}
