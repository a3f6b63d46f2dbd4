#include "vtkRadiositySceneSource.h"

#include "vtkMuseumScene.h"

#include "CornellBoxScene.h"
#include "FurnaceSphereScene.h"
#include "PebblePileScene.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <exception>
#include <string>

vtkStandardNewMacro(vtkRadiositySceneSource);

vtkRadiositySceneSource::vtkRadiositySceneSource()
  : Scene(CORNELL_BOX)
  , TargetFaceCount(100000)
  , PebbleCount(1000)
  , Seed(1)
  , FurnaceReflectance(0.5)
  , FurnaceEmission(1.0)
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
const char* SceneName(int scene)
{
  switch (scene)
  {
    case vtkRadiositySceneSource::CORNELL_BOX:
      return "CornellBox";
    case vtkRadiositySceneSource::MUSEUM:
      return "Museum";
    case vtkRadiositySceneSource::FURNACE_SPHERE:
      return "FurnaceSphere";
    default:
      return "Pebbles";
  }
}

vtkNew<vtkFloatArray> ColourArray(const char* name, const fcr::LargeVector<fcr::Colour>& colours)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
  float* out = array->GetPointer(0);
  for (std::size_t f = 0; f < colours.size(); ++f)
  {
    out[3 * f] = colours[f][0];
    out[3 * f + 1] = colours[f][1];
    out[3 * f + 2] = colours[f][2];
  }
  return array;
}

/// The scene as polydata: float points, triangles, Reflectance, Emission, part ids and names.
void ToPolyData(const fcr::SceneMesh& scene, const char* idName, const char* namesName, vtkPolyData* output)
{
  const auto& mesh = scene.Mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t p = 0; p < mesh.Points.size(); ++p)
  {
    points->SetPoint(static_cast<vtkIdType>(p), mesh.Points[p].data());
  }
  const vtkIdType faces = mesh.FaceCount();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(faces + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    offsets->SetValue(f, 3 * f);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(3 * f + k, static_cast<vtkIdType>(mesh.Triangles[f][k]));
    }
  }
  offsets->SetValue(faces, 3 * faces);
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetCellData()->AddArray(ColourArray("Reflectance", scene.Reflectance));
  output->GetCellData()->AddArray(ColourArray("Emission", scene.Emission));
  vtkNew<vtkIntArray> parts;
  parts->SetName(idName);
  parts->SetNumberOfValues(faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    parts->SetValue(f, scene.PartIds[f]);
  }
  output->GetCellData()->AddArray(parts);
  vtkNew<vtkStringArray> names;
  names->SetName(namesName);
  for (const std::string& name : scene.PartNames)
  {
    names->InsertNextValue(name);
  }
  output->GetFieldData()->AddArray(names);
}
}

int vtkRadiositySceneSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("The output is not vtkPolyData.");
    return 0;
  }
  const double target = static_cast<double>(this->TargetFaceCount);
  // Progress of the scene's own steps fills 0 .. 0.9; the copy into VTK arrays the rest.
  auto progress = [this](double fraction) { this->UpdateProgress(0.9 * fraction); };
  fcr::SceneMesh scene;
  try
  {
    switch (this->Scene)
    {
      case CORNELL_BOX:
        scene = fcr::MakeCornellBox();
        break;
      case MUSEUM:
      {
        std::string problem;
        if (!vtkMuseumScene::Make(target, scene, progress, problem))
        {
          vtkErrorMacro("The museum scene could not be made: " << problem << ".");
          return 0;
        }
        break;
      }
      case FURNACE_SPHERE:
        scene = fcr::MakeFurnaceSphere(target, static_cast<float>(this->FurnaceReflectance),
          static_cast<float>(this->FurnaceEmission));
        break;
      default:
      {
        fcr::PebblePileSettings settings;
        settings.PebbleCount = this->PebbleCount;
        settings.TargetFaces = target;
        settings.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
        scene = fcr::MakePebblePile(settings, progress);
      }
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("The scene " << SceneName(this->Scene) << " could not be made (" << e.what()
                               << "); try a smaller TargetFaceCount.");
    return 0;
  }
  this->UpdateProgress(0.9);
  const bool cornell = this->Scene == CORNELL_BOX;
  ToPolyData(scene, cornell ? "QuadId" : "PartId", cornell ? "QuadNames" : "PartNames", output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRadiositySceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << SceneName(this->Scene) << "\n";
  os << indent << "TargetFaceCount: " << this->TargetFaceCount << "\n";
  os << indent << "PebbleCount: " << this->PebbleCount << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "FurnaceReflectance: " << this->FurnaceReflectance << "\n";
  os << indent << "FurnaceEmission: " << this->FurnaceEmission << "\n";
}
