// BenchmarkHierarchy: seconds and peak memory of vtkFaceClusterHierarchy against
// vtkQuadricDecimation (reducing the same mesh to 1%), side by side on procedurally generated
// meshes. Each measurement runs in a fresh child process so its peak memory is its own; the
// median of --runs runs is reported.
//
//   BenchmarkHierarchy [--faces 100000,1000000,3000000] [--runs 3] [--skip-decimation]
//
// The mesh is a closed torus with bumps (ridges in two directions), so clustering meets
// curvature everywhere and no flat region makes it easy.

#include "BenchmarkSupport.h"
#include "vtkFaceClusterHierarchy.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// A bumpy torus with about `faces` triangles (u x v quads, u = 2 v, two triangles each).
vtkSmartPointer<vtkPolyData> BumpyTorus(long faces)
{
  const long v = std::max(3L, std::lround(std::sqrt(faces / 4.0)));
  const long u = 2 * v;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(u * v);
  const double R = 1.0, r = 0.4;
  for (long i = 0; i < u; ++i)
  {
    const double a = 2.0 * M_PI * double(i) / double(u);
    for (long j = 0; j < v; ++j)
    {
      const double b = 2.0 * M_PI * double(j) / double(v);
      const double bump = 1.0 + 0.08 * std::sin(9.0 * a) * std::cos(6.0 * b) + 0.03 * std::sin(31.0 * a + 17.0 * b);
      const double rr = r * bump;
      points->SetPoint(i * v + j, (R + rr * std::cos(b)) * std::cos(a), (R + rr * std::cos(b)) * std::sin(a),
        rr * std::sin(b));
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(2 * u * v, 6 * u * v);
  for (long i = 0; i < u; ++i)
  {
    for (long j = 0; j < v; ++j)
    {
      const vtkIdType p00 = i * v + j, p10 = ((i + 1) % u) * v + j, p01 = i * v + (j + 1) % v,
                      p11 = ((i + 1) % u) * v + (j + 1) % v;
      const vtkIdType t0[3] = { p00, p10, p11 };
      const vtkIdType t1[3] = { p00, p11, p01 };
      polys->InsertNextCell(3, t0);
      polys->InsertNextCell(3, t1);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

struct Measurement
{
  double Seconds = 0.0;
  double PeakMiB = 0.0;     ///< peak resident memory of the process
  double IncreaseMiB = 0.0; ///< peak minus the resident memory before the filter ran
  long Faces = 0;
  long OutputCells = 0;
};

/// One measurement, in a child process of its own.
Measurement InChild(long faces, bool decimation)
{
  return benchmark::InChild<Measurement>(
    [&]() {
      Measurement m;
      vtkSmartPointer<vtkPolyData> mesh = BumpyTorus(faces);
      m.Faces = mesh->GetNumberOfCells();
      const long before = benchmark::StatusKilobytes("VmRSS:");
      const auto start = std::chrono::steady_clock::now();
      if (decimation)
      {
        vtkNew<vtkQuadricDecimation> decimate;
        decimate->SetInputData(mesh);
        decimate->SetTargetReduction(0.99);
        decimate->Update();
        m.OutputCells = decimate->GetOutput()->GetNumberOfCells();
      }
      else
      {
        vtkNew<vtkFaceClusterHierarchy> hierarchy;
        hierarchy->SetInputData(mesh);
        hierarchy->Update();
        vtkDataArray* topology = hierarchy->GetOutput()->GetFieldData()->GetArray("FaceClusterHierarchyTopology");
        m.OutputCells = topology ? topology->GetNumberOfTuples() : 0;
      }
      m.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const long peak = benchmark::StatusKilobytes("VmHWM:");
      m.PeakMiB = peak / 1024.0;
      m.IncreaseMiB = (peak - before) / 1024.0;
      return m;
    },
    std::to_string(faces) + " faces, " + (decimation ? "decimation" : "hierarchy"));
}

/// A result that is not what the filter should give fails the benchmark (and its ctest smoke run).
void Validate(const Measurement& m, bool decimation)
{
  const bool ok = decimation ? (m.OutputCells > m.Faces / 200 && m.OutputCells < m.Faces / 50)
                             : m.OutputCells == 2 * m.Faces - 1; // the torus is one piece: one tree
  if (!ok)
  {
    std::fprintf(stderr, "%s on %ld faces gave %ld %s\n", decimation ? "decimation" : "hierarchy", m.Faces,
      m.OutputCells, decimation ? "cells" : "nodes");
    std::exit(1);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<long> sizes = { 100000, 1000000, 3000000 };
  int runs = 3;
  bool decimation = true;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--faces" && i + 1 < argc)
    {
      sizes = benchmark::NumberList(argv[++i]);
    }
    else if (arg == "--runs" && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--skip-decimation")
    {
      decimation = false;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--faces N,N,...] [--runs N] [--skip-decimation]\n", argv[0]);
      return 2;
    }
  }

  std::printf("bumpy torus; median of %d runs, each in its own process; memory = peak RSS (increase over the mesh)\n", runs);
  std::printf("%10s | %-26s %9s %19s | %-26s %9s %19s | %8s\n", "faces", "vtkFaceClusterHierarchy", "s", "peak MiB (+)",
    "vtkQuadricDecimation 1%", "s", "peak MiB (+)", "speedup");
  double firstPerFaceLog = 0.0;
  for (const long size : sizes)
  {
    std::vector<Measurement> ours, theirs;
    for (int r = 0; r < runs; ++r)
    {
      ours.push_back(InChild(size, false));
      Validate(ours.back(), false);
      if (decimation)
      {
        theirs.push_back(InChild(size, true));
        Validate(theirs.back(), true);
      }
    }
    const Measurement h = benchmark::Median(ours);
    const double perFaceLog = h.Seconds / (double(h.Faces) * std::log2(double(h.Faces)));
    if (firstPerFaceLog == 0.0)
    {
      firstPerFaceLog = perFaceLog;
    }
    std::printf("%10ld | %-26s %9.2f %10.0f (+%6.0f) |", h.Faces, "", h.Seconds, h.PeakMiB, h.IncreaseMiB);
    if (decimation)
    {
      const Measurement q = benchmark::Median(theirs);
      std::printf(" %-26s %9.2f %10.0f (+%6.0f) | %7.1fx", "", q.Seconds, q.PeakMiB, q.IncreaseMiB, q.Seconds / h.Seconds);
    }
    std::printf("   s/(k log2 k) relative to the first size: %.2f\n", perFaceLog / firstPerFaceLog);
    std::fflush(stdout);
  }
  return 0;
}
