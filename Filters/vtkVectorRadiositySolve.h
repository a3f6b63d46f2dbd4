/**
 * @class   vtkVectorRadiositySolve
 * @brief   face cluster radiosity: diffuse interreflection over the face cluster hierarchy
 *
 * vtkVectorRadiositySolve computes the radiosity of every face of a mesh prepared by
 * vtkFaceClusterHierarchy, with the hierarchical solver of Willmott, Heckbert and Garland
 * ("Face Cluster Radiosity", 1999). Light travels along links between transport elements:
 * volume clusters over the mesh's connected pieces, the face clusters of the hierarchy, the
 * input faces and regular sub-faces below them. A link carries an irradiance vector from the
 * source's power vector, so every face of a curved cluster takes max(n . E, 0) for its own
 * normal n. Links whose estimated error is above Epsilon times the emitted power are split
 * (the larger element first); between refinements the solver gathers and pushes and pulls
 * until the total power settles. Elements are made only where refinement opens them, so the
 * cost follows the lighting, not the polygon count.
 *
 * Input: the output of vtkFaceClusterHierarchy (triangles, with the hierarchy in field data;
 * a hierarchy that is missing or was built for another mesh is refused) with two cell arrays
 * selected by SetInputArrayToProcess:
 * - index 0, default "Reflectance": diffuse reflectance per colour channel, each in [0, 1);
 * - index 1, default "Emission": radiant exitance per channel, W per unit area, at least 0.
 * Both may have 3 components (RGB) or 1 (grey, used for all three channels). NaN, reflectance
 * of 1 or more, and negative emission are refused with the number of offending faces. When no
 * face emits, the output is computed anyway (all zero) with a warning.
 *
 * Output port 0 ("Radiosity" in ParaView): the input (every point, cell and field array passed
 * through, the hierarchy included) plus the double cell arrays "Radiosity" and "Irradiance"
 * (3 components, W per unit area, on the side the face's normal points to), with
 * "RadiosityBack" and "IrradianceBack" when TwoSided, and the solve's statistics as field
 * arrays "RadiositySolve*" (see Documentation/solver-arrays.md). Results of an earlier solve
 * on the input are replaced, and dropped when the input is refused.
 *
 * Output port 1 ("Transport Elements"): the elements the solution ended on (the leaves of the
 * element hierarchy), as triangles: a cluster or face leaf contributes its input faces (on the
 * mesh's points), a sub-face its own triangle. Cell arrays "ElementId", "ElementLevel",
 * "ElementKind" (0 volume cluster, 1 face cluster, 2 face, 3 sub-face), "ElementSide",
 * "ElementLinks", "FaceId" and "Radiosity". With GenerateElementOutput off it stays empty.
 *
 * Method PROGRESSIVE solves the same input instead with progressive (shooting) radiosity on
 * the input faces (Cohen et al. 1988, see fcr::ProgressiveRadiosity), the baseline face cluster
 * radiosity is compared against: no hierarchy is needed (one in the input is ignored), the
 * properties of the face cluster solve (Epsilon to TimeLimit, TransferMode) do not apply, faces
 * act on their front side only (TwoSided is ignored, with a warning), output port 1 is empty,
 * and the statistics are those that apply plus its own (see Documentation/solver-arrays.md).
 *
 * Progress is reported while the solve refines (or shoots); an abort leaves both outputs empty,
 * with a warning.
 *
 * @warning The result does not depend on NumberOfThreads; the same Seed gives the same result.
 *
 * @sa
 * vtkFaceClusterHierarchy, which prepares the input. Andrew J. Willmott, Paul S. Heckbert,
 * Michael Garland, "Face Cluster Radiosity", Eurographics Rendering Workshop 1999.
 */

#ifndef vtkVectorRadiositySolve_h
#define vtkVectorRadiositySolve_h

#include "FaceClusterRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

namespace fcr
{
struct RadiositySettings;
struct SurfaceMaterials;
}

class FACECLUSTERRADIOSITYFILTERS_EXPORT vtkVectorRadiositySolve : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with the solver's defaults: Epsilon 1e-4, SamplesPerLink 16, MinimumAreaFraction
   * 1e-6, MaximumIterations 200, ConvergenceTolerance 1e-5, OccludedEpsilonFactor 0.25,
   * TwoSided off, TransferMode Vector, NumberOfThreads 0 (all cores), Seed 1999; reflectance
   * from the cell array "Reflectance", emission from "Emission".
   */
  static vtkVectorRadiositySolve* New();
  vtkTypeMacro(vtkVectorRadiositySolve, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The method: FACE_CLUSTER (default), face cluster radiosity over the input's hierarchy;
   * VOLUME_CLUSTER, hierarchical radiosity with volume clustering (HRVC: a k-d tree of volume
   * clusters directly over the input faces, the light pushed down to the faces at every
   * iteration; needs no hierarchy, for comparison, its cost grows at least linearly with the
   * face count); or PROGRESSIVE, progressive shooting radiosity on the input faces with
   * ray-cast form factors (for comparison; its cost grows with the square of the face count).
   */
  enum Methods
  {
    FACE_CLUSTER = 0,
    VOLUME_CLUSTER = 1,
    PROGRESSIVE = 2
  };

  ///@{
  /**
   * The method, FACE_CLUSTER (default), VOLUME_CLUSTER or PROGRESSIVE; see Methods. Other
   * values are refused.
   */
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  void SetMethodToFaceCluster() { this->SetMethod(FACE_CLUSTER); }
  void SetMethodToVolumeCluster() { this->SetMethod(VOLUME_CLUSTER); }
  void SetMethodToProgressive() { this->SetMethod(PROGRESSIVE); }
  const char* GetMethodAsString() const;
  ///@}

  ///@{
  /**
   * PROGRESSIVE only. Shooting stops when the unshot power is below this fraction of the emitted
   * power (default 1e-3), or after MaximumShots shots (0: no limit; default 100000), whichever
   * comes first. The form factor of each receiving face is evaluated at ReceiverSamples points
   * on it (1, the default: its centroid), each with VisibilityRays rays to points on the shooting
   * face (default 4).
   */
  vtkSetClampMacro(ProgressiveTolerance, double, 0.0, 1.0);
  vtkGetMacro(ProgressiveTolerance, double);
  vtkSetClampMacro(MaximumShots, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumShots, int);
  vtkSetClampMacro(ReceiverSamples, int, 1, 64);
  vtkGetMacro(ReceiverSamples, int);
  vtkSetClampMacro(VisibilityRays, int, 1, 64);
  vtkGetMacro(VisibilityRays, int);
  ///@}

  /**
   * How a link carries light: VECTOR, irradiance and power vectors (the paper's method; curved
   * clusters shade smoothly), or SCALAR, one irradiance for all faces of a cluster whatever
   * their orientation (faceted where clusters are coarse; for comparison).
   */
  enum TransferModes
  {
    VECTOR = 0,
    SCALAR = 1
  };

  ///@{
  /**
   * Largest error a link may carry, as a fraction of the scene's emitted power. Smaller is
   * more accurate and slower (more links, finer elements). Default 1e-4.
   */
  vtkSetClampMacro(Epsilon, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /**
   * Sample point pairs per link, for its transport, visibility (rays) and error estimate.
   * More samples find small occluders and shadow boundaries more reliably. Default 16.
   */
  vtkSetClampMacro(SamplesPerLink, int, 1, 256);
  vtkGetMacro(SamplesPerLink, int);
  ///@}

  ///@{
  /**
   * Faces and sub-faces no larger than this fraction of the scene's total area are not split,
   * which bounds refinement near contacts and corners. Default 1e-6.
   */
  vtkSetClampMacro(MinimumAreaFraction, double, 0.0, 1.0);
  vtkGetMacro(MinimumAreaFraction, double);
  ///@}

  ///@{
  /**
   * Gather / push-pull sweeps at most, over all refinement passes. The solve stops there
   * unconverged (RadiositySolveConverged is then 0). Default 200.
   */
  vtkSetClampMacro(MaximumIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * The inner iteration stops when the total power changes by less than this fraction from
   * one sweep to the next. Default 1e-5.
   */
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Links that are partly occluded are refined against this fraction of Epsilon, so shadow
   * boundaries get finer elements than unoccluded transport. Default 0.25.
   */
  vtkSetClampMacro(OccludedEpsilonFactor, double, 0.0, 1.0);
  vtkGetMacro(OccludedEpsilonFactor, double);
  ///@}

  ///@{
  /**
   * Stepped refinement (default off): Epsilon falls in passes from 1e-2 by a factor 4 down to
   * Epsilon, each pass followed by a gather, so that the finer links are judged by the light the
   * coarser ones moved. At about the same time per setting it was the more accurate solve on the
   * bunny box (region L1 0.037 against 0.041 at Epsilon 1e-4), about as accurate on the museum,
   * and less accurate on several analytic scenes (a ball in a uniform
   * room, direct light under a coaxial disk; Documentation/methods.md). Off: refinement goes to
   * Epsilon from the first pass. The budgets (MaximumElements, MaximumLinks, TimeLimit) step
   * whatever this says.
   */
  vtkSetMacro(SteppedRefinement, bool);
  vtkGetMacro(SteppedRefinement, bool);
  vtkBooleanMacro(SteppedRefinement, bool);
  ///@}

  ///@{
  /**
   * Form factor closure (default on): each leaf's form factors are brought to sum to 1 where
   * probe rays find it enclosed by surfaces that send light, never above 1 elsewhere, the change
   * shared among its links by their error bounds (Documentation/solver.md). Off only to measure
   * what it corrects: energy balance in closed scenes and high reflectance suffer without it.
   */
  vtkSetMacro(FormFactorClosure, bool);
  vtkGetMacro(FormFactorClosure, bool);
  vtkBooleanMacro(FormFactorClosure, bool);
  ///@}

  ///@{
  /**
   * When on, faces emit and reflect on both sides (each side its own elements, both with the
   * face's reflectance and emission), and the output also has RadiosityBack and
   * IrradianceBack. When off, faces act only on the side their normal (right-hand vertex
   * order) points to. Default off.
   */
  vtkSetMacro(TwoSided, bool);
  vtkGetMacro(TwoSided, bool);
  vtkBooleanMacro(TwoSided, bool);
  ///@}

  ///@{
  /**
   * How links carry light, VECTOR (default) or SCALAR; see TransferModes.
   */
  vtkSetClampMacro(TransferMode, int, VECTOR, SCALAR);
  vtkGetMacro(TransferMode, int);
  void SetTransferModeToVector() { this->SetTransferMode(VECTOR); }
  void SetTransferModeToScalar() { this->SetTransferMode(SCALAR); }
  const char* GetTransferModeAsString() const;
  ///@}

  ///@{
  /**
   * Threads for link estimation, gathering and post-processing, at most (they are oneTBB's
   * pool, one per core, shared with Embree); 0 uses all. The result is the same for any number.
   * Default 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Seed of the sample patterns on the elements; the same seed gives the same result bit for
   * bit. Default 1999.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Budgets instead of exhaustion, 0 for none (the default): the most transport elements, the
   * most links, and the seconds the solve may take. When one would be exceeded the solver stops
   * refining, keeps the links it has (some over their error bound), finishes the solution on the
   * elements it has, and says so in a warning and in the statistics RadiositySolveBudgetReached
   * (0 none, 1 elements, 2 links, 3 time), RadiositySolveLinksOverError and
   * RadiositySolveEpsilonReached. Under any budget Epsilon falls in passes from 1e-2 by a factor
   * 4 down to Epsilon, so that where refinement stops the whole scene is refined to the last
   * finished step (EpsilonReached) rather than parts of it to Epsilon. The element and link
   * budgets are never exceeded and keep the result deterministic; a time limit makes it depend
   * on the machine's speed, never stops the first (coarsest) pass, and does not count the setup
   * and post-processing (linear in the face count).
   */
  vtkSetClampMacro(MaximumElements, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumElements, vtkIdType);
  vtkSetClampMacro(MaximumLinks, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumLinks, vtkIdType);
  vtkSetClampMacro(TimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /**
   * Keep what a solve prepares from the input's geometry alone (its triangles and the decoded,
   * checked hierarchy) until that geometry changes, so that a solve of the same input with
   * other settings (Epsilon, other materials, the array selection) starts sooner: at a million
   * triangles about 0.3 to 0.45 s of 1.5 to 1.8 s, with 44 MB held between solves (the
   * triangles; the decoded hierarchy is a view of the input's arrays, which it keeps alive). The
   * geometry counts as changed when the input's points, cell arrays or hierarchy field arrays
   * are other objects or their modification times moved: call Modified() on points or arrays
   * edited in place, as VTK asks. Switching Method between FaceCluster and VolumeCluster makes
   * it again. The Embree ray-casting scene is made afresh for every solve. The result is the
   * same either way. Default on; off frees that memory after each solve. The statistic
   * RadiositySolveSetupReused says whether a solve reused it.
   */
  vtkSetMacro(CacheSetup, bool);
  vtkGetMacro(CacheSetup, bool);
  vtkBooleanMacro(CacheSetup, bool);
  ///@}

  ///@{
  /**
   * Fill output port 1 with the transport elements (one cell per input face, so its memory and
   * time grow with the mesh: at a million triangles 99 MiB and 0.45 to 0.5 s of a 2.7 to 2.9 s
   * solve, measured on the museum of Documentation/cost-against-polygons.md). Off leaves port 1
   * empty, for a solve whose elements nobody looks at (baking radiosity in a script); port 0 is
   * the same either way. Default on.
   */
  vtkSetMacro(GenerateElementOutput, bool);
  vtkGetMacro(GenerateElementOutput, bool);
  vtkBooleanMacro(GenerateElementOutput, bool);
  ///@}

  ///@{
  /**
   * FaceCluster and VolumeCluster: build the ray scene with Embree's fast Morton build (about
   * 0.6 of the build time, rays about 10% slower), rebuilt with Embree's default build once the
   * solve has cast four rays per face (fcr::AdaptiveRayScene). Faster for coarse solves of large
   * meshes, where the build is most of the ray work (the bunny box, 96,664 faces, at Epsilon
   * 7e-3: 41.1 -> 32.2 ms); slower for the museum at 1e-4 (1M faces: the solve 1.068x, the
   * filter 1.023x; 100k: the filter 1.052x), which is why it is off by default. The result is
   * the same but for rays grazing an edge (Documentation/solver.md, "The ray scene"). Default off.
   */
  vtkSetMacro(FastRayScene, bool);
  vtkGetMacro(FastRayScene, bool);
  vtkBooleanMacro(FastRayScene, bool);
  ///@}

  /**
   * Names of the arrays this filter adds.
   */
  static const char* RadiosityArrayName() { return "Radiosity"; }
  static const char* IrradianceArrayName() { return "Irradiance"; }
  static const char* RadiosityBackArrayName() { return "RadiosityBack"; }
  static const char* IrradianceBackArrayName() { return "IrradianceBack"; }
  /**
   * Field arrays with the solution's sub-faces (one tuple per sub-face leaf on the side the
   * normal points to): the input face it lies in (id type), its corners as barycentric weights
   * of that face's corners (9 floats: corner 0's three weights, then corner 1's, corner 2's),
   * and its radiosity and irradiance (3 doubles each). vtkRadiosityToPoints turns them into the
   * refined mesh (RefinedMesh on).
   */
  static const char* SubFaceFaceArrayName() { return "SubFaceInputFace"; }
  static const char* SubFaceCornersArrayName() { return "SubFaceCorners"; }
  static const char* SubFaceRadiosityArrayName() { return "SubFaceRadiosity"; }
  static const char* SubFaceIrradianceArrayName() { return "SubFaceIrradiance"; }
  /**
   * Prefix of the field arrays holding the solve's statistics.
   */
  static const char* StatisticsPrefix() { return "RadiositySolve"; }

protected:
  vtkVectorRadiositySolve();
  ~vtkVectorRadiositySolve() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Method PROGRESSIVE on the input already copied to `output`.
  int SolveProgressive(vtkPolyData* input, vtkPolyData* output);
  /// Reads and checks the selected reflectance and emission arrays; false (with an error) when
  /// one is missing, of the wrong shape or out of range; warns when no face emits.
  bool ReadMaterials(vtkPolyData* input, fcr::SurfaceMaterials& materials);
  /// The properties as the core solver's settings.
  fcr::RadiositySettings Settings() const;

  // Defaults are fcr::RadiositySettings', set in the constructor.
  double Epsilon;
  int SamplesPerLink;
  double MinimumAreaFraction;
  int MaximumIterations;
  double ConvergenceTolerance;
  double OccludedEpsilonFactor;
  bool FormFactorClosure;
  bool SteppedRefinement;
  bool TwoSided;
  int TransferMode;
  int NumberOfThreads;
  int Seed;
  int Method;
  double ProgressiveTolerance;
  int MaximumShots;
  int ReceiverSamples;
  int VisibilityRays;
  vtkIdType MaximumElements;
  vtkIdType MaximumLinks;
  double TimeLimit;
  bool CacheSetup;
  bool GenerateElementOutput;
  bool FastRayScene;

private:
  /// The geometry a solve prepares from its input (CacheSetup).
  struct PreparedInput;
  std::unique_ptr<PreparedInput> Prepared;

  vtkVectorRadiositySolve(const vtkVectorRadiositySolve&) = delete;
  void operator=(const vtkVectorRadiositySolve&) = delete;
};

#endif
