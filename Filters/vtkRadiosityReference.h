/**
 * @class   vtkRadiosityReference
 * @brief   Monte Carlo reference radiosity per face, with its standard error
 *
 * vtkRadiosityReference estimates the radiosity of every face of a mesh without bias, by
 * tracing paths, so that any other result (vtkVectorRadiositySolve's, another program's) can be
 * checked against it face by face. For face f, B_f = e_f + rho_f H_f, H_f the irradiance
 * averaged over the face. Each of PathsPerFace paths starts at a uniform point of the face and
 * follows cosine-weighted directions from surface to surface; at every point it reaches, one
 * point drawn on the emitters (by emitted power) and a shadow ray add the direct light (next
 * event estimation). Emission is counted only that way, never again when a bounce meets an
 * emitter. After RouletteDepth reflections Russian roulette ends paths without bias. The mean
 * over a face's paths is its estimate; their spread gives the standard error, which falls as
 * 1 / sqrt(PathsPerFace).
 *
 * Input: any vtkPolyData (polygons and strips are triangulated, their cell data copied;
 * vertex and line cells are dropped with a warning) with two cell arrays selected by
 * SetInputArrayToProcess, as for vtkVectorRadiositySolve:
 * - index 0, default "Reflectance": diffuse reflectance per colour channel, each in [0, 1);
 * - index 1, default "Emission": radiant exitance per channel, W per unit area, at least 0.
 * Both may have 3 components (RGB) or 1 (grey). No face cluster hierarchy is needed.
 *
 * Output: the (triangulated) input with every array passed through, plus the double cell arrays
 * "Radiosity", "Irradiance" and "RadiosityStandardError" (3 components, W per unit area, on the
 * side the normal points to; the same names and units as vtkVectorRadiositySolve's, so the two
 * compare one to one), with "RadiosityBack", "IrradianceBack" and
 * "RadiosityBackStandardError" when TwoSided; and field arrays "RadiosityReferencePaths",
 * "RadiosityReferenceRays", "RadiosityReferenceSeconds", "RadiosityReferencePathsPerFace",
 * "RadiosityReferenceSeed". Results of an earlier solve or reference on the input are replaced.
 *
 * A face emits and reflects only on the side its normal (right-hand vertex order) points to: a
 * path that meets the back of a face finds black and ends. With TwoSided both sides act.
 *
 * Progress is reported as faces finish; an abort leaves the output empty, with a warning.
 *
 * @warning The cost is PathsPerFace paths per face (twice as many when TwoSided), each of about
 * 1 / (1 - rho) bounces and two rays per bounce: use it to check, not to light large scenes.
 * The result does not depend on NumberOfThreads; the same Seed gives the same result.
 *
 * @sa
 * vtkVectorRadiositySolve, whose output this checks. James T. Kajiya, "The Rendering
 * Equation", SIGGRAPH 1986; Eric Veach, "Robust Monte Carlo Methods for Light Transport
 * Simulation", 1997 (next event estimation, Russian roulette).
 */

#ifndef vtkRadiosityReference_h
#define vtkRadiosityReference_h

#include "FaceClusterRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class FACECLUSTERRADIOSITYFILTERS_EXPORT vtkRadiosityReference : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with PathsPerFace 256, RouletteDepth 3, MaximumDepth 0 (no limit), TwoSided off,
   * NumberOfThreads 0 (all cores), Seed 1999; reflectance from the cell array "Reflectance",
   * emission from "Emission".
   */
  static vtkRadiosityReference* New();
  vtkTypeMacro(vtkRadiosityReference, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Paths started on every face (and on every back side when TwoSided). The standard error
   * falls as 1 / sqrt(PathsPerFace); the time grows in proportion. Default 256.
   */
  vtkSetClampMacro(PathsPerFace, int, 2, VTK_INT_MAX);
  vtkGetMacro(PathsPerFace, int);
  ///@}

  ///@{
  /**
   * Reflections every path takes (while it stays in the scene) before Russian roulette may end
   * it; after that a path continues with probability max channel of the reflectance it meets,
   * and weighs that much more. Roulette changes only the variance, not the mean. Default 3.
   */
  vtkSetClampMacro(RouletteDepth, int, 0, VTK_INT_MAX);
  vtkGetMacro(RouletteDepth, int);
  ///@}

  ///@{
  /**
   * Bounces per path at most; 0 for no limit (the default, unbiased). A limit d leaves out light
   * that arrives after more than d reflections: a bias below (max rho)^d of the result.
   */
  vtkSetClampMacro(MaximumDepth, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumDepth, int);
  ///@}

  ///@{
  /**
   * When on, faces emit and reflect on both sides (both with the face's reflectance and
   * emission), and the output also has RadiosityBack, IrradianceBack and
   * RadiosityBackStandardError. When off, faces act only on the side their normal points to.
   * Default off.
   */
  vtkSetMacro(TwoSided, bool);
  vtkGetMacro(TwoSided, bool);
  vtkBooleanMacro(TwoSided, bool);
  ///@}

  ///@{
  /**
   * Threads tracing paths, at most (they are oneTBB's pool, one per core); 0 uses all. The
   * result is the same for any number. Default 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Seed of the random paths: every face draws from its own stream seeded from (Seed, face,
   * side), so the same seed gives the same result bit for bit; another seed, an independent
   * estimate. Default 1999.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  /**
   * Names of the arrays this filter adds.
   */
  static const char* RadiosityStandardErrorArrayName() { return "RadiosityStandardError"; }
  static const char* RadiosityBackStandardErrorArrayName() { return "RadiosityBackStandardError"; }
  /**
   * Prefix of the field arrays holding the run's statistics.
   */
  static const char* StatisticsPrefix() { return "RadiosityReference"; }

protected:
  vtkRadiosityReference();
  ~vtkRadiosityReference() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int PathsPerFace;
  int RouletteDepth;
  int MaximumDepth;
  bool TwoSided;
  int NumberOfThreads;
  int Seed;

private:
  vtkRadiosityReference(const vtkRadiosityReference&) = delete;
  void operator=(const vtkRadiosityReference&) = delete;
};

#endif
