/**
 * @class   vtkRadiosityToPoints
 * @brief   per-vertex radiosity and display colours from the per-face radiosity of a solve
 *
 * vtkRadiosityToPoints is the last stage of face cluster radiosity (vtkFaceClusterHierarchy ->
 * vtkVectorRadiositySolve -> vtkRadiosityToPoints). It averages the selected cell array
 * (default "Radiosity", 3 components or 1 for grey) over the faces around every vertex, weighted
 * by their corner angle there (default) or their area, so that the mesh can be drawn with smooth
 * (Gouraud) interpolation. It never averages across a crease sharper than FeatureAngle, across a
 * material boundary (faces whose cell arrays ReflectanceArrayName or EmissionArrayName differ;
 * arrays that are absent are ignored), across a boundary or non-manifold edge, or between faces
 * wound against each other: there the vertex is split, as vtkPolyDataNormals splits sharp edges,
 * and each group of faces around the vertex gets its own point (copying the input point's data).
 *
 * Output: the same triangles in the same order (cell data and field data unchanged), on the split
 * points, with every input point array copied, plus the point arrays "Radiosity" (3 components,
 * double, physical values) and "RadiosityColor" (unsigned char RGB: radiosity times the exposure,
 * clamped to [0, 1], gamma encoded), and the field array "RadiosityToPointsExposure" holding the
 * exposure used. Polygons and strips are triangulated first (their cell data copied to their
 * triangles); vertex and line cells are dropped with a warning.
 *
 * A missing radiosity array is an error (the input passes through); an empty input gives an empty
 * output and a warning.
 *
 * @sa vtkVectorRadiositySolve, vtkPolyDataNormals
 */

#ifndef vtkRadiosityToPoints_h
#define vtkRadiosityToPoints_h

#include "FaceClusterRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for ReadSubFaces
#include <vector> // for ReadSubFaces

class vtkCellData;
namespace fcr
{
struct RefinedPiece;
struct RefinedMesh;
}

class FACECLUSTERRADIOSITYFILTERS_EXPORT vtkRadiosityToPoints : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with FeatureAngle 30, Weighting ANGLE, Exposure 0 (automatic), Gamma SRGB,
   * GammaValue 2.2, RefinedMesh off, radiosity from the cell array "Radiosity", materials from "Reflectance" and
   * "Emission".
   */
  static vtkRadiosityToPoints* New();
  vtkTypeMacro(vtkRadiosityToPoints, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Weightings
  {
    AREA = 0,
    ANGLE = 1
  };
  enum GammaModes
  {
    SRGB = 0,
    POWER = 1
  };

  ///@{
  /**
   * Faces whose normals differ by more than this angle (degrees) are not averaged across; the
   * vertex is split there. Default 30.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * How the faces around a vertex are weighed: AREA (their area) or ANGLE (their corner angle at
   * the vertex, default).
   */
  vtkSetClampMacro(Weighting, int, AREA, ANGLE);
  vtkGetMacro(Weighting, int);
  void SetWeightingToArea() { this->SetWeighting(AREA); }
  void SetWeightingToAngle() { this->SetWeighting(ANGLE); }
  ///@}

  ///@{
  /**
   * Cell arrays that define materials: faces whose values in either differ are never averaged.
   * Defaults "Reflectance" and "Emission"; an array the input lacks is ignored. Points of faces
   * that emit (any channel of the emission array above 0) are left out of the automatic exposure.
   */
  vtkSetStringMacro(ReflectanceArrayName);
  vtkGetStringMacro(ReflectanceArrayName);
  vtkSetStringMacro(EmissionArrayName);
  vtkGetStringMacro(EmissionArrayName);
  ///@}

  ///@{
  /**
   * Factor from radiosity to linear display values for RadiosityColor. 0 (default) is automatic:
   * the 99th percentile, by count, of the luminance 0.2126 R + 0.7152 G + 0.0722 B of the
   * non-emitting output points is mapped to 1 (the rule of fcr.rendering.radiosity_exposure).
   */
  vtkSetClampMacro(Exposure, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Exposure, double);
  ///@}

  ///@{
  /**
   * Encoding of the clamped linear values: SRGB (the sRGB curve, default) or POWER
   * (value^(1/GammaValue)).
   */
  vtkSetClampMacro(Gamma, int, SRGB, POWER);
  vtkGetMacro(Gamma, int);
  void SetGammaToSRGB() { this->SetGamma(SRGB); }
  void SetGammaToPower() { this->SetGamma(POWER); }
  vtkSetClampMacro(GammaValue, double, 0.01, 100.0);
  vtkGetMacro(GammaValue, double);
  ///@}

  ///@{
  /**
   * Output the solution's refined mesh (default off): every input face that the solver split
   * into sub-faces is replaced by those sub-faces as cells (their own Radiosity and Irradiance,
   * the face's other cell data, and the cell array "InputFaceId" naming the input face of every
   * output cell), so a shadow edge inside a big face shows. The new points take the weighted
   * mean of the sub-faces around them, shared with the neighbouring face's sub-faces where no
   * crease or material edge separates them; the faces' own corners keep their values. Needs
   * the sub-face field arrays of vtkVectorRadiositySolve (SubFace*) and its "Radiosity" as the
   * selected array; without them the output is the unrefined mesh, with a warning.
   */
  vtkSetMacro(RefinedMesh, bool);
  vtkGetMacro(RefinedMesh, bool);
  vtkBooleanMacro(RefinedMesh, bool);
  ///@}

  static const char* RadiosityArrayName() { return "Radiosity"; }
  static const char* InputFaceIdArrayName() { return "InputFaceId"; }
  static const char* ColorArrayName() { return "RadiosityColor"; }
  static const char* ExposureArrayName() { return "RadiosityToPointsExposure"; }

protected:
  vtkRadiosityToPoints();
  ~vtkRadiosityToPoints() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle;
  int Weighting;
  char* ReflectanceArrayName;
  char* EmissionArrayName;
  double Exposure;
  int Gamma;
  double GammaValue;
  bool RefinedMesh;

private:
  /// The solver's sub-faces of the input, or false and why not.
  bool ReadSubFaces(vtkPolyData* input, bool triangulated, const std::string& radiosityName,
    std::vector<fcr::RefinedPiece>& pieces, std::string& why) const;
  /// The input's cell data on the refined mesh's cells, with the sub-faces' own solution.
  void RefinedCellData(vtkPolyData* input, const fcr::RefinedMesh& refined, vtkCellData* out) const;

  vtkRadiosityToPoints(const vtkRadiosityToPoints&) = delete;
  void operator=(const vtkRadiosityToPoints&) = delete;
};

#endif
