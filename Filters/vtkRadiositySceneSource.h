/**
 * @class   vtkRadiositySceneSource
 * @brief   ready-made scenes with materials for face cluster radiosity
 *
 * vtkRadiositySceneSource has no input. It makes a triangle mesh with the cell arrays
 * "Reflectance" (3 components, float, each in [0, 1)) and "Emission" (3 components, float,
 * radiant exitance in W per square unit of the scene's length), ready for
 * vtkFaceClusterHierarchy -> vtkVectorRadiositySolve -> vtkRadiosityToPoints. Every face emits
 * and reflects on the side its right-hand normal points to. The cell array "PartId" names the
 * part of the scene a face belongs to (an index into the field array "PartNames"); the Cornell
 * box calls them "QuadId" and "QuadNames", as Data/cornell_box.vtp does.
 *
 * Scenes (SetScene):
 * - CORNELL_BOX: the published Cornell box, in millimetres, compiled into the library; the same
 *   mesh as Data/cornell_box.vtp (9,470 triangles). TargetFaceCount does not apply.
 * - MUSEUM: a 12 m x 8 m x 4.5 m gallery in metres (y up) with a skylight, two hanging area
 *   lights and coloured walls; a flagstone floor (a displaced grid), a two-tier podium
 *   (an implicit rounded-box union sampled by vtkSampleFunction and polygonised by
 *   vtkFlyingEdges3D) and two Stanford bunnies (compiled in from Data/bunny.vtp, refined by
 *   vtkLoopSubdivisionFilter or, below their own 3,674 faces, reduced by vtkQuadricDecimation).
 *   TargetFaceCount changes only the tessellation; the floor takes up what the other parts leave,
 *   so the count lands close to the target.
 * - FURNACE_SPHERE: a closed unit sphere seen from inside (normals inwards), uniform grey
 *   FurnaceReflectance and FurnaceEmission; the exact answer is B = e / (1 - rho) everywhere.
 * - PEBBLES: PebbleCount separate closed pebbles (random flat, bumped, turned ellipsoids of about
 *   5 cm, metres, y up) piled in a cone on a floor under a square light; Seed chooses them.
 *
 * The same properties always give the same mesh, bit for bit. Big scenes report progress.
 *
 * @warning The museum at several million faces takes seconds to tens of seconds, mostly in
 * sampling the podium's implicit function; above about 130,000 podium faces the contour is
 * refined by vtkLinearSubdivisionFilter instead of being sampled finer.
 *
 * @sa vtkFaceClusterHierarchy, vtkVectorRadiositySolve, vtkRadiosityToPoints
 */

#ifndef vtkRadiositySceneSource_h
#define vtkRadiositySceneSource_h

#include "FaceClusterRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class FACECLUSTERRADIOSITYFILTERS_EXPORT vtkRadiositySceneSource : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with Scene CORNELL_BOX, TargetFaceCount 100000, PebbleCount 1000, Seed 1,
   * FurnaceReflectance 0.5 and FurnaceEmission 1.
   */
  static vtkRadiositySceneSource* New();
  vtkTypeMacro(vtkRadiositySceneSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scenes
  {
    CORNELL_BOX = 0,
    MUSEUM = 1,
    FURNACE_SPHERE = 2,
    PEBBLES = 3
  };

  ///@{
  /**
   * Which scene to make (see the class description). Default CORNELL_BOX.
   */
  vtkSetClampMacro(Scene, int, CORNELL_BOX, PEBBLES);
  vtkGetMacro(Scene, int);
  void SetSceneToCornellBox() { this->SetScene(CORNELL_BOX); }
  void SetSceneToMuseum() { this->SetScene(MUSEUM); }
  void SetSceneToFurnaceSphere() { this->SetScene(FURNACE_SPHERE); }
  void SetSceneToPebbles() { this->SetScene(PEBBLES); }
  ///@}

  ///@{
  /**
   * About how many triangles the museum, the furnace sphere and the pebble pile should have
   * (100 to 50,000,000; default 100,000). Only the tessellation follows it, never the layout.
   * The Cornell box has its published tessellation.
   */
  vtkSetClampMacro(TargetFaceCount, vtkIdType, 100, 50000000);
  vtkGetMacro(TargetFaceCount, vtkIdType);
  ///@}

  ///@{
  /**
   * Number of pebbles in the pile (1 to 100,000; default 1,000). The pebbles share nine tenths
   * of TargetFaceCount, each at least 12 faces.
   */
  vtkSetClampMacro(PebbleCount, int, 1, 100000);
  vtkGetMacro(PebbleCount, int);
  ///@}

  ///@{
  /**
   * Seed of the pebbles' shapes, places and colours (default 1); the same seed gives the same
   * pile bit for bit.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Grey reflectance (0 to 0.99, default 0.5) and emission (W/m^2, at least 0, default 1) of every
   * face of the furnace sphere.
   */
  vtkSetClampMacro(FurnaceReflectance, double, 0.0, 0.99);
  vtkGetMacro(FurnaceReflectance, double);
  vtkSetClampMacro(FurnaceEmission, double, 0.0, VTK_FLOAT_MAX);
  vtkGetMacro(FurnaceEmission, double);
  ///@}

protected:
  vtkRadiositySceneSource();
  ~vtkRadiositySceneSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scene;
  vtkIdType TargetFaceCount;
  int PebbleCount;
  int Seed;
  double FurnaceReflectance;
  double FurnaceEmission;

private:
  vtkRadiositySceneSource(const vtkRadiositySceneSource&) = delete;
  void operator=(const vtkRadiositySceneSource&) = delete;
};

#endif
