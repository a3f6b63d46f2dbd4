#pragma once
/// @file RadiositySettings.h
/// @brief What the solver is asked to do (settings) and what it reports back (statistics).

#include <cstdint>

namespace fcr
{

/// How a link carries light (paper section 3.2 against figure 7c).
enum class TransferMode : int
{
  /// Irradiance and power vectors: a cluster's faces each take max(n . E, 0) from one vector,
  /// so curved and folded clusters shade smoothly.
  Vector = 0,
  /// Scalar irradiance: every face of a cluster receives the same amount whatever its
  /// orientation (faceting where clusters are coarse); for comparison only.
  Scalar = 1
};

struct RadiositySettings
{
  /// Largest error a link may carry, as a fraction of the scene's emitted power. Smaller is
  /// more accurate and slower.
  double Epsilon = 1e-4;
  /// Sample point pairs per link for its transport, visibility and error estimate.
  int SamplesPerLink = 16;
  /// Faces and sub-faces smaller than this fraction of the scene's total area are not split.
  double MinimumAreaFraction = 1e-6;
  /// Gather / push-pull sweeps at most (over all refinement passes).
  int MaximumIterations = 200;
  /// The inner iteration stops when the total power changes by less than this (relative).
  double ConvergenceTolerance = 1e-5;
  /// Partly occluded links are refined against this fraction of Epsilon (shadow boundaries).
  double OccludedEpsilonFactor = 0.25;
  /// Faces emit and reflect on both sides (each side its own element), not only on the side
  /// their normal points to.
  bool TwoSided = false;
  TransferMode Mode = TransferMode::Vector;
  /// Hierarchical radiosity with volume clustering (HRVC), the baseline of the paper: meant for
  /// a SingleFaceForest, so the volume clusters lie directly over the faces. A volume cluster
  /// sends its mean radiosity through its faces' own orientations (sampled per link), and one
  /// that ends the element hierarchy pushes its irradiance to every face it holds at every
  /// push-pull to learn its power: O(faces) per iteration, where a face cluster's power vector
  /// costs O(1). Vector transfer only (Mode is ignored).
  bool VolumeClustering = false;
  /// 0: one thread per core. The result does not depend on it.
  unsigned ThreadCount = 0;
  /// Seeds the sample patterns; the same seed gives the same result bit for bit.
  std::uint64_t Seed = 1999;
  /// Scale each leaf's irradiance so that its form factors sum to 1 where it is enclosed and
  /// never exceed 1 elsewhere (FormFactorClosure.h); off only to measure what it corrects.
  bool FormFactorClosure = true;
  /// With FormFactorClosure and face clusters: close what each leaf sends too, so that an
  /// enclosed leaf's links deliver all the light its faces leave with (FormFactorClosure.h,
  /// "source closure"); off only to measure what it corrects.
  bool SourceClosure = true;
  /// Weigh the light a link carries from an opened cluster by what its sample pairs see of the
  /// cluster's uneven reflected radiosity (TransportLink::SourceKernels); off only to measure
  /// what it corrects.
  bool ReflectionWeights = true;

  /// Refine in passes of falling Epsilon (from 1e-2, a factor 4 per pass, down to Epsilon),
  /// each pass followed by its gather, so that the finer links are judged by the light the
  /// coarser ones have moved. Off by default: better on the bunny box at about the same time
  /// (region L1 0.037 against 0.041 at Epsilon 1e-4, 0.024 against 0.027 at 3e-5), about the
  /// same on the museum, but worse on several analytic tests (a ball in a uniform room, worst
  /// face 0.20 against 0.17 off; the coaxial disk at h = 2, 8.4e-4 against 1.7e-4; HRVC's
  /// energy residual in a closed room 0.0045 against 0.00003), `methods.md`. Budgets always
  /// step, whatever this says.
  bool SteppedRefinement = false;

  /// Budgets, 0 for none. With any of them, refinement steps (SteppedRefinement, whatever it
  /// says); when a budget would be exceeded the solver
  /// stops refining: links over the error bound are kept as they are, and the solution is
  /// finished on the elements it has. The element and link budgets are never exceeded and keep
  /// the result deterministic; the time limit is checked at every link decision after the first
  /// (coarsest) pass, which always finishes, and makes the result depend on the machine.
  std::int64_t MaximumElements = 0;
  std::int64_t MaximumLinks = 0;
  double TimeLimitSeconds = 0.0;
};

/// Which budget stopped the refinement (RadiosityStatistics::BudgetReached).
enum class Budget : int
{
  None = 0,
  Elements = 1,
  Links = 2,
  Time = 3
};

/// Counters and timings of one solve.
struct RadiosityStatistics
{
  int Iterations = 0;        ///< gather / push-pull sweeps
  int RefinementPasses = 0;  ///< times the links were re-examined
  bool Converged = false;
  bool Aborted = false;
  /// The first budget that stopped a split (the solution is then coarser than Epsilon asks).
  Budget BudgetReached = Budget::None;
  /// Links of the final solution kept over their error bound because of a budget.
  std::int64_t LinksOverError = 0;
  /// The smallest Epsilon to which a whole refinement pass finished within the budgets (under a
  /// budget, Epsilon falls from 1e-2 by a factor 4 per pass); Epsilon itself without budgets,
  /// 0 when not even the first pass fit.
  double EpsilonReached = 0.0;

  std::int64_t ElementsCreated = 0; ///< all transport elements, by kind below
  std::int64_t VolumeClusterElements = 0;
  std::int64_t FaceClusterElements = 0;
  std::int64_t FaceElements = 0;
  std::int64_t SubFaceElements = 0;
  std::int64_t LeafElements = 0; ///< elements the solution is evaluated on

  std::int64_t LinksCreated = 0; ///< links estimated (including those later refined)
  std::int64_t Links = 0;        ///< links in the final solution
  std::int64_t SelfLinks = 0;    ///< self links still open at the end (transfer within a cluster)
  std::int64_t RaysCast = 0;
  /// Faces visited to learn the power of leaf volume clusters, over all push-pulls (volume
  /// clustering only; 0 for face clusters, whose power vectors make this unnecessary).
  std::int64_t FacePushes = 0;
  /// Leaves the form factor closure corrected, and the smallest and largest form factor sum
  /// of a leaf before it (1 everywhere for a perfect estimate in a closed scene).
  std::int64_t ClosedLeaves = 0;
  double SmallestFormFactorSum = 1.0;
  double LargestFormFactorSum = 1.0;

  std::int64_t HierarchyNodesTouched = 0; ///< face cluster tree nodes that became elements
  std::int64_t HierarchyNodesPresent = 0; ///< nodes of the face cluster tree

  double SetupSeconds = 0.0;       ///< ray-casting scene, per-face sums, volume clusters
  double RefineSeconds = 0.0;      ///< link estimation (samples, rays) and splitting
  /// Of RefineSeconds: the form factor and source closures after each refinement pass (each
  /// gathers over every link at unit radiosity; FormFactorClosure.h).
  double ClosureSeconds = 0.0;
  double GatherSeconds = 0.0;
  double PushPullSeconds = 0.0;
  double PostProcessSeconds = 0.0; ///< per-face radiosity from the leaves' irradiance

  double EmittedPower = 0.0;  ///< sum A e over faces (mean of the channels), W in scene units
  double AbsorbedPower = 0.0; ///< sum A (1 - rho) H over faces (mean of the channels)
  /// |absorbed - emitted| / emitted; near 0 for a closed scene.
  double EnergyResidual = 0.0;
};

} // namespace fcr
