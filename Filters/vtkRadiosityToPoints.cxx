#include "vtkRadiosityToPoints.h"

#include "vtkSelectedCellArray.h"

#include "vtkPolyDataTriangles.h"

#include "VertexRadiosity.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <exception>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRadiosityToPoints);

vtkRadiosityToPoints::vtkRadiosityToPoints()
  : FeatureAngle(30.0)
  , Weighting(ANGLE)
  , ReflectanceArrayName(nullptr)
  , EmissionArrayName(nullptr)
  , Exposure(0.0)
  , Gamma(SRGB)
  , GammaValue(2.2)
{
  this->SetReflectanceArrayName("Reflectance");
  this->SetEmissionArrayName("Emission");
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, RadiosityArrayName());
}

vtkRadiosityToPoints::~vtkRadiosityToPoints()
{
  this->SetReflectanceArrayName(nullptr);
  this->SetEmissionArrayName(nullptr);
}

namespace
{
/// The cell array `name` if it has one value per face, else null.
vtkDataArray* MaterialArray(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = name && *name ? mesh->GetCellData()->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() == mesh->GetNumberOfCells() ? array : nullptr;
}

/// One id per face, equal exactly when the faces' values in every array agree; empty without arrays.
std::vector<std::int64_t> MaterialIds(const std::vector<vtkDataArray*>& arrays, vtkIdType faces)
{
  std::vector<std::int64_t> ids;
  if (arrays.empty())
  {
    return ids;
  }
  ids.resize(faces);
  std::map<std::vector<double>, std::int64_t> known;
  std::vector<double> key;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    key.clear();
    for (vtkDataArray* array : arrays)
    {
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        key.push_back(array->GetComponent(f, c));
      }
    }
    ids[f] = known.emplace(key, static_cast<std::int64_t>(known.size())).first->second;
  }
  return ids;
}
}

int vtkRadiosityToPoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* original = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!original || !output)
  {
    vtkErrorMacro("Input or output is not vtkPolyData.");
    return 0;
  }
  output->ShallowCopy(original);
  if (original->GetNumberOfCells() == 0 || original->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("The input has no cells; there are no vertices to give radiosity.");
    output->Initialize();
    return 1;
  }
  std::string name;
  vtkDataArray* cellRadiosity = vtkSelectedCellArray::Get(this, 0, original, RadiosityArrayName(), name);
  if (!cellRadiosity)
  {
    vtkErrorMacro("The input has no cell array '" << name << "' (radiosity per face, 3 components): apply "
                  << "VectorRadiositySolve (vtkVectorRadiositySolve) first, or select another cell array.");
    return 0;
  }
  if (cellRadiosity->GetNumberOfComponents() != 3 && cellRadiosity->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The cell array '" << name << "' has " << cellRadiosity->GetNumberOfComponents()
                                     << " components; it needs 3 (red, green, blue) or 1 (grey).");
    return 0;
  }

  // Polygons and strips become triangles (cell data copied); vertices and lines are dropped.
  vtkSmartPointer<vtkPolyData> input = original;
  const vtkIdType dropped = original->GetNumberOfVerts() + original->GetNumberOfLines();
  bool needsTriangles = dropped > 0 || original->GetNumberOfStrips() > 0;
  if (!needsTriangles)
  {
    vtkIdType size;
    const vtkIdType* ids;
    vtkCellArray* polys = original->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells() && !needsTriangles; ++c)
    {
      polys->GetCellAtId(c, size, ids);
      needsTriangles = size != 3;
    }
  }
  if (needsTriangles)
  {
    if (dropped > 0)
    {
      vtkWarningMacro("Dropped " << dropped << " vertex and line cells; only surfaces get vertex radiosity.");
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(original);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    input = triangles->GetOutput();
    cellRadiosity = input->GetCellData()->GetArray(cellRadiosity->GetName());
    if (!cellRadiosity || input->GetNumberOfCells() == 0)
    {
      vtkWarningMacro("The input has no polygons; there are no vertices to give radiosity.");
      output->Initialize();
      return 1;
    }
  }

  fcr::TriangleMesh mesh;
  std::string problem;
  if (!vtkPolyDataTriangles::ToTriangleMesh(input, mesh, problem))
  {
    vtkErrorMacro("The input cannot be read as a triangle mesh: " << problem << ".");
    output->ShallowCopy(original);
    return 0;
  }
  const vtkIdType faces = input->GetNumberOfCells();
  if (cellRadiosity->GetNumberOfTuples() != faces)
  {
    vtkErrorMacro("The cell array '" << name << "' has " << cellRadiosity->GetNumberOfTuples() << " values for "
                                     << faces << " faces.");
    output->ShallowCopy(original);
    return 0;
  }
  const int components = cellRadiosity->GetNumberOfComponents();
  std::vector<fcr::Vector3> faceRadiosity(faces);
  vtkIdType nonFinite = 0;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      faceRadiosity[f][c] = cellRadiosity->GetComponent(f, components == 3 ? c : 0);
    }
    nonFinite += faceRadiosity[f].allFinite() ? 0 : 1;
  }
  if (nonFinite > 0)
  {
    vtkErrorMacro(<< nonFinite << " of " << faces << " faces of the cell array '" << name
                  << "' have a NaN or infinite value; there is no colour for them.");
    output->ShallowCopy(original);
    return 0;
  }
  std::vector<vtkDataArray*> materialArrays;
  vtkDataArray* emission = MaterialArray(input, this->EmissionArrayName);
  for (vtkDataArray* array : { MaterialArray(input, this->ReflectanceArrayName), emission })
  {
    if (array)
    {
      materialArrays.push_back(array);
    }
  }
  fcr::VertexRadiositySettings settings;
  settings.FeatureAngleDegrees = this->FeatureAngle;
  settings.Weighting = this->Weighting == AREA ? fcr::VertexWeighting::Area : fcr::VertexWeighting::Angle;
  fcr::VertexRadiosityResult result;
  try
  {
    result = fcr::ComputeVertexRadiosity(mesh, faceRadiosity, MaterialIds(materialArrays, faces), settings);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Vertex radiosity failed: " << e.what() << ".");
    return 0;
  }
  this->UpdateProgress(0.7);

  // Points: the input's, then the split copies; point data copied the same way.
  const vtkIdType outputPoints = static_cast<vtkIdType>(result.PointSource.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(outputPoints);
  vtkPointData* inPD = input->GetPointData();
  vtkNew<vtkPointData> outPD;
  outPD->CopyAllocate(inPD, outputPoints);
  for (vtkIdType p = 0; p < outputPoints; ++p)
  {
    const vtkIdType source = result.PointSource[p];
    points->SetPoint(p, input->GetPoint(source));
    outPD->CopyData(inPD, source, p);
  }
  outPD->RemoveArray(RadiosityArrayName());
  outPD->RemoveArray(ColorArrayName());

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(faces + 1);
  connectivity->SetNumberOfTuples(3 * faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    offsets->SetValue(f, 3 * f);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(3 * f + k, result.Triangles[f][k]);
    }
  }
  offsets->SetValue(faces, 3 * faces);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  // Exposure over the points that belong to faces, emitters left out.
  double exposure = this->Exposure;
  if (!(exposure > 0.0))
  {
    std::vector<fcr::Vector3> used;
    std::vector<char> emitting;
    for (vtkIdType p = 0; p < outputPoints; ++p)
    {
      const fcr::Index face = result.PointFace[p];
      if (face < 0)
      {
        continue;
      }
      used.push_back(result.Radiosity[p]);
      bool emits = false;
      for (int c = 0; emission && c < emission->GetNumberOfComponents(); ++c)
      {
        emits = emits || emission->GetComponent(face, c) > 0.0;
      }
      emitting.push_back(emits ? 1 : 0);
    }
    exposure = fcr::AutomaticExposure(used, emitting);
  }
  vtkNew<vtkDoubleArray> radiosity;
  radiosity->SetName(RadiosityArrayName());
  radiosity->SetNumberOfComponents(3);
  radiosity->SetNumberOfTuples(outputPoints);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName(ColorArrayName());
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(outputPoints);
  const fcr::GammaMode gamma = this->Gamma == POWER ? fcr::GammaMode::Power : fcr::GammaMode::SRGB;
  for (vtkIdType p = 0; p < outputPoints; ++p)
  {
    radiosity->SetTypedTuple(p, result.Radiosity[p].data());
    const std::array<std::uint8_t, 3> rgb = fcr::DisplayColour(result.Radiosity[p], exposure, gamma, this->GammaValue);
    colours->SetTypedTuple(p, rgb.data());
  }
  outPD->AddArray(radiosity);
  outPD->AddArray(colours);

  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->ShallowCopy(outPD);
  output->GetCellData()->ShallowCopy(input->GetCellData());
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  output->GetFieldData()->RemoveArray(ExposureArrayName());
  vtkNew<vtkDoubleArray> exposureArray;
  exposureArray->SetName(ExposureArrayName());
  exposureArray->InsertNextValue(exposure);
  output->GetFieldData()->AddArray(exposureArray);
  vtkDebugMacro("Vertex radiosity: " << faces << " faces, " << outputPoints << " points (" << result.SplitPoints
                                     << " from splits), exposure " << exposure);
  return 1;
}

void vtkRadiosityToPoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Weighting: " << (this->Weighting == AREA ? "Area" : "Angle") << "\n";
  os << indent << "ReflectanceArrayName: " << (this->ReflectanceArrayName ? this->ReflectanceArrayName : "(none)")
     << "\n";
  os << indent << "EmissionArrayName: " << (this->EmissionArrayName ? this->EmissionArrayName : "(none)") << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "Gamma: " << (this->Gamma == POWER ? "Power" : "SRGB") << "\n";
  os << indent << "GammaValue: " << this->GammaValue << "\n";
}
