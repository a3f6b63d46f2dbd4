// BenchmarkSolver: what the face cluster radiosity solve costs, and how that cost stays flat
// as the polygon count grows (the paper's central claim). For each scene and size it prints the
// median of --runs runs, each in a fresh child process: seconds of the hierarchy build (done
// once per model) and of the solve by phase, elements, links, rays, how much of the hierarchy
// the solve touched, memory, and the energy balance.
//
//   BenchmarkSolver [--scenes cornell,torus] [--faces 100000,1000000] [--runs 3] [--epsilon 1e-4]
//                   [--data DIR]
//
// cornell: Data/cornell_box.vtp, the published Cornell box (open at the front).
// torus:   a closed grey room (one red wall) with a ceiling lamp and a bumpy torus on the
//          floor tessellated to --faces triangles; the room itself stays at 1,536 triangles.

#include "BenchmarkSupport.h"
#include "MeshFixtures.h"

#include "EmbreeRayCaster.h"
#include "FaceClusterBuilder.h"
#include "RadiositySolver.h"
#include "vtkPolyDataTriangles.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

using namespace fcr;

struct Scene
{
  TriangleMesh Mesh;
  SurfaceMaterials Materials;
  bool Closed = false;
};

Scene CornellBox(const std::string& data)
{
  Scene scene;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((data + "/cornell_box.vtp").c_str());
  reader->Update();
  vtkPolyData* input = reader->GetOutput();
  std::string problem;
  if (!vtkPolyDataTriangles::ToTriangleMesh(input, scene.Mesh, problem))
  {
    std::fprintf(stderr, "%s/cornell_box.vtp: %s\n", data.c_str(), problem.c_str());
    std::exit(1);
  }
  vtkDataArray* rho = input->GetCellData()->GetArray("Reflectance");
  vtkDataArray* emission = input->GetCellData()->GetArray("Emission");
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Reflectance.push_back(Vector3(rho->GetTuple3(f)));
    scene.Materials.Emission.push_back(Vector3(emission->GetTuple3(f)));
  }
  return scene;
}

Scene TorusRoom(long faces)
{
  Scene scene;
  scene.Closed = true;
  TriangleMesh room = fixtures::Cube(16);
  fixtures::Flip(room);
  for (Vector3& p : room.Points)
  {
    p = Vector3(6.0 * p.x() - 3.0, 6.0 * p.y() - 3.0, 3.0 * p.z());
  }
  const Index walls = room.FaceCount();
  TriangleMesh torus = fixtures::BumpyTorus(std::max(3, int(std::lround(std::sqrt(faces / 4.0)))));
  fixtures::Append(room, torus, Vector3(0.0, 0.0, 0.5));
  scene.Mesh = std::move(room);
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    const Triangle& t = scene.Mesh.Triangles[f];
    const Vector3 c = (scene.Mesh.Points[t[0]] + scene.Mesh.Points[t[1]] + scene.Mesh.Points[t[2]]) / 3.0;
    Vector3 rho(0.6, 0.6, 0.6), e = Vector3::Zero();
    if (f >= walls)
    {
      rho = Vector3(0.8, 0.5, 0.2);
    }
    else if (c.x() < -2.999)
    {
      rho = Vector3(0.7, 0.1, 0.1);
    }
    else if (c.z() > 2.999 && std::abs(c.x()) < 1.0 && std::abs(c.y()) < 1.0)
    {
      e = Vector3(20.0, 18.0, 15.0);
    }
    scene.Materials.Reflectance.push_back(rho);
    scene.Materials.Emission.push_back(e);
  }
  return scene;
}

struct Measurement
{
  long Faces = 0;
  double HierarchySeconds = 0.0;
  double Seconds = 0.0;  ///< the solve: ray-casting scene, setup, refinement, gather, push-pull, post-processing
  double CpuSeconds = 0.0; ///< processor time of the solve, all threads (less disturbed by a busy machine)
  double SolveMiB = 0.0; ///< resident memory the solve added (rays scene, elements, links, results)
  double PeakMiB = 0.0;  ///< peak resident memory of the process
  RadiosityStatistics Stats;
};

Measurement Run(const std::string& name, long faces, double epsilon, const std::string& data)
{
  Measurement m;
  const Scene scene = name == "cornell" ? CornellBox(data) : TorusRoom(faces);
  m.Faces = scene.Mesh.FaceCount();
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  const FaceClusterCost cost{ FaceClusterWeights() }; // the filter's default weights
  auto start = std::chrono::steady_clock::now();
  FaceClusterBuilder(cost).Build(scene.Mesh, tree, report);
  m.HierarchySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const long before = benchmark::StatusKilobytes("VmRSS:");
  const double cpuBefore = benchmark::CpuSeconds();
  start = std::chrono::steady_clock::now();
  EmbreeRayCaster rays(scene.Mesh);
  RadiositySettings settings;
  settings.Epsilon = epsilon;
  RadiositySolver solver(scene.Mesh, tree, scene.Materials, rays, settings);
  solver.Solve();
  m.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.CpuSeconds = benchmark::CpuSeconds() - cpuBefore;
  m.SolveMiB = (benchmark::StatusKilobytes("VmRSS:") - before) / 1024.0;
  m.PeakMiB = benchmark::StatusKilobytes("VmHWM:") / 1024.0;
  m.Stats = solver.Statistics();
  return m;
}

/// A result that is not what the solver should give fails the benchmark (and its smoke test):
/// not converged, no links, or a closed scene that loses or gains a fifth of its light. (The
/// energy residual itself is in the table; see Documentation/solver.md for what it is now.)
void Validate(const std::string& name, const Measurement& m, bool closed)
{
  const RadiosityStatistics& s = m.Stats;
  if (!s.Converged || s.Links <= 0 || (closed && s.EnergyResidual > 0.2))
  {
    std::fprintf(stderr, "%s at %ld faces: converged %d, %lld links, energy residual %.4f\n", name.c_str(), m.Faces,
      int(s.Converged), (long long)s.Links, s.EnergyResidual);
    std::exit(1);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> scenes = { "cornell", "torus" };
  std::vector<long> sizes = { 100000, 1000000 };
  int runs = 3;
  double epsilon = RadiositySettings().Epsilon;
  std::string data = FCR_DATA_DIR;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--faces" && i + 1 < argc)
    {
      sizes = benchmark::NumberList(argv[++i]);
    }
    else if (arg == "--scenes" && i + 1 < argc)
    {
      scenes.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');)
      {
        scenes.push_back(item);
      }
    }
    else if (arg == "--runs" && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--epsilon" && i + 1 < argc)
    {
      epsilon = std::atof(argv[++i]);
    }
    else if (arg == "--data" && i + 1 < argc)
    {
      data = argv[++i];
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--scenes cornell,torus] [--faces N,N] [--runs N] [--epsilon E] [--data DIR]\n", argv[0]);
      return 2;
    }
  }

  std::printf("epsilon %g; median of %d runs, each in its own process\n", epsilon, runs);
  std::printf("%-8s %9s | %9s | %8s %7s %7s %7s %7s %7s %7s | %4s %8s %8s %9s %9s %7s | %7s %7s | %8s\n", "scene", "faces",
    "hier. s", "solve s", "cpu s", "setup", "refine", "gather", "pushp.", "post", "it", "elements", "leaves", "links", "rays",
    "touched", "solveMiB", "peakMiB", "residual");
  for (const std::string& name : scenes)
  {
    const std::vector<long> counts = name == "cornell" ? std::vector<long>{ 0 } : sizes;
    for (const long faces : counts)
    {
      std::vector<Measurement> measured;
      for (int r = 0; r < runs; ++r)
      {
        measured.push_back(benchmark::InChild<Measurement>(
          [&]() { return Run(name, faces, epsilon, data); }, name + " " + std::to_string(faces)));
        Validate(name, measured.back(), name != "cornell");
      }
      const Measurement m = benchmark::Median(measured);
      const RadiosityStatistics& s = m.Stats;
      const double phases = s.RefineSeconds + s.GatherSeconds + s.PushPullSeconds + s.PostProcessSeconds;
      std::printf("%-8s %9ld | %9.2f | %8.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f | %4d %8lld %8lld %9lld %9lld %6.2f%% | %7.1f %7.0f | %8.2e\n",
        name.c_str(), m.Faces, m.HierarchySeconds, m.Seconds, m.CpuSeconds, m.Seconds - phases, s.RefineSeconds, s.GatherSeconds,
        s.PushPullSeconds, s.PostProcessSeconds, s.Iterations, (long long)s.ElementsCreated, (long long)s.LeafElements,
        (long long)s.Links, (long long)s.RaysCast, 100.0 * double(s.HierarchyNodesTouched) / double(s.HierarchyNodesPresent),
        m.SolveMiB, m.PeakMiB, s.EnergyResidual);
      std::fflush(stdout);
    }
  }
  return 0;
}
