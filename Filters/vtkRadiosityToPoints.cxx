#include "vtkRadiosityToPoints.h"

#include "vtkSelectedCellArray.h"

#include "vtkPolyDataTriangles.h"

#include "RefinedVertexRadiosity.h"
#include "VertexRadiosity.h"
#include "vtkVectorRadiositySolve.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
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
  , RefinedMesh(false)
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
  // Aborted upstream (this VTK flags an aborted filter's outputs, and CheckAbort sees it): the empty
  // input is no fault of the user's, so no warning about it.
  if (this->CheckAbort())
  {
    output->Initialize();
    return 1;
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
  vtkIdType dropped = 0;
  vtkSmartPointer<vtkPolyData> input = vtkPolyDataTriangles::OnlyTriangles(original, dropped);
  const bool needsTriangles = input.GetPointer() != original;
  if (dropped > 0)
  {
    vtkWarningMacro("Dropped " << dropped << " vertex and line cells; only surfaces get vertex radiosity.");
  }
  if (needsTriangles)
  {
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

  // Exposure over the points that belong to faces, emitters left out (the coarse points, so
  // that the refined mesh is drawn with the same exposure).
  double exposure = this->Exposure;
  const vtkIdType coarsePoints = static_cast<vtkIdType>(result.PointSource.size());
  if (!(exposure > 0.0))
  {
    std::vector<fcr::Vector3> used;
    std::vector<char> emitting;
    for (vtkIdType p = 0; p < coarsePoints; ++p)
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

  fcr::RefinedMesh refined;
  bool useRefined = false;
  if (this->RefinedMesh)
  {
    std::vector<fcr::RefinedPiece> pieces;
    std::string why;
    if (!this->ReadSubFaces(input, needsTriangles, name, pieces, why))
    {
      vtkWarningMacro("RefinedMesh: " << why << "; the output is the unrefined mesh.");
    }
    else
    {
      try
      {
        refined = fcr::BuildRefinedMesh(mesh, result, pieces, settings);
        useRefined = true;
      }
      catch (const std::exception& e)
      {
        vtkWarningMacro("RefinedMesh: the sub-face arrays do not fit the mesh (" << e.what()
                                                                                 << "); the output is the unrefined mesh.");
      }
    }
  }
  this->UpdateProgress(0.85);

  // Points: the input's, then the split copies (their data copied), then the refined mesh's new
  // points (their data interpolated in their face).
  const vtkIdType outputPoints = useRefined ? static_cast<vtkIdType>(refined.Points.size()) : coarsePoints;
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(outputPoints);
  vtkPointData* inPD = input->GetPointData();
  vtkNew<vtkPointData> outPD;
  outPD->InterpolateAllocate(inPD, outputPoints);
  vtkNew<vtkIdList> corners;
  corners->SetNumberOfIds(3);
  for (vtkIdType p = 0; p < outputPoints; ++p)
  {
    if (p < coarsePoints)
    {
      const vtkIdType source = result.PointSource[p];
      points->SetPoint(p, input->GetPoint(source));
      outPD->CopyData(inPD, source, p);
      continue;
    }
    points->SetPoint(p, refined.Points[p].data());
    const fcr::Index face = refined.NewPointFace[p - coarsePoints];
    const std::array<float, 3>& w = refined.NewPointWeights[p - coarsePoints];
    double weights[3] = { w[0], w[1], w[2] };
    for (int k = 0; k < 3; ++k)
    {
      corners->SetId(k, mesh.Triangles[face][k]);
    }
    outPD->InterpolatePoint(inPD, p, corners, weights);
  }
  outPD->RemoveArray(RadiosityArrayName());
  outPD->RemoveArray(ColorArrayName());

  const std::vector<fcr::Triangle>& triangles = useRefined ? refined.Triangles : result.Triangles;
  const vtkIdType cells = static_cast<vtkIdType>(triangles.size());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(cells + 1);
  connectivity->SetNumberOfTuples(3 * cells);
  for (vtkIdType f = 0; f < cells; ++f)
  {
    offsets->SetValue(f, 3 * f);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(3 * f + k, triangles[f][k]);
    }
  }
  offsets->SetValue(cells, 3 * cells);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  const std::vector<fcr::Vector3>& pointRadiosity = useRefined ? refined.Radiosity : result.Radiosity;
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
    radiosity->SetTypedTuple(p, pointRadiosity[p].data());
    const std::array<std::uint8_t, 3> rgb = fcr::DisplayColour(pointRadiosity[p], exposure, gamma, this->GammaValue);
    colours->SetTypedTuple(p, rgb.data());
  }
  outPD->AddArray(radiosity);
  outPD->AddArray(colours);

  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->ShallowCopy(outPD);
  if (useRefined)
  {
    this->RefinedCellData(input, refined, output->GetCellData());
  }
  else
  {
    output->GetCellData()->ShallowCopy(input->GetCellData());
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  output->GetFieldData()->RemoveArray(ExposureArrayName());
  vtkNew<vtkDoubleArray> exposureArray;
  exposureArray->SetName(ExposureArrayName());
  exposureArray->InsertNextValue(exposure);
  output->GetFieldData()->AddArray(exposureArray);
  vtkDebugMacro("Vertex radiosity: " << faces << " faces, " << cells << " output triangles, " << outputPoints
                                     << " points (" << result.SplitPoints << " from splits), exposure " << exposure);
  return 1;
}

bool vtkRadiosityToPoints::ReadSubFaces(vtkPolyData* input, bool triangulated, const std::string& radiosityName,
  std::vector<fcr::RefinedPiece>& pieces, std::string& why) const
{
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* faces = fd->GetArray(vtkVectorRadiositySolve::SubFaceFaceArrayName());
  vtkDataArray* corners = fd->GetArray(vtkVectorRadiositySolve::SubFaceCornersArrayName());
  vtkDataArray* values = fd->GetArray(vtkVectorRadiositySolve::SubFaceRadiosityArrayName());
  if (!faces || !corners || !values)
  {
    why = "the input has no sub-face field arrays (SubFace*); light it with VectorRadiositySolve "
          "(vtkVectorRadiositySolve)";
    return false;
  }
  if (radiosityName != vtkVectorRadiositySolve::RadiosityArrayName())
  {
    why = "the sub-faces carry the solver's '" + std::string(vtkVectorRadiositySolve::RadiosityArrayName()) +
      "', not the selected cell array '" + radiosityName + "'";
    return false;
  }
  if (triangulated)
  {
    why = "the input is not all triangles, so its faces are not the solver's";
    return false;
  }
  const vtkIdType count = faces->GetNumberOfTuples();
  if (faces->GetNumberOfComponents() != 1 || corners->GetNumberOfComponents() != 9 ||
    values->GetNumberOfComponents() != 3 || corners->GetNumberOfTuples() != count ||
    values->GetNumberOfTuples() != count)
  {
    why = "the sub-face field arrays do not have one tuple per sub-face (1, 9 and 3 components)";
    return false;
  }
  pieces.resize(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    fcr::RefinedPiece& piece = pieces[i];
    piece.Face = static_cast<fcr::Index>(faces->GetComponent(i, 0));
    for (int k = 0; k < 9; ++k)
    {
      piece.Barycentric[k / 3][k % 3] = static_cast<float>(corners->GetComponent(i, k));
    }
    for (int c = 0; c < 3; ++c)
    {
      piece.Radiosity[c] = values->GetComponent(i, c);
    }
  }
  return true;
}

void vtkRadiosityToPoints::RefinedCellData(vtkPolyData* input, const fcr::RefinedMesh& refined, vtkCellData* out) const
{
  vtkCellData* in = input->GetCellData();
  const vtkIdType cells = static_cast<vtkIdType>(refined.Triangles.size());
  out->CopyAllocate(in, cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    out->CopyData(in, refined.TriangleFace[c], c);
  }
  // The sub-faces' own solution replaces their face's.
  vtkFieldData* fd = input->GetFieldData();
  const std::pair<const char*, const char*> replaced[2] = {
    { vtkVectorRadiositySolve::RadiosityArrayName(), vtkVectorRadiositySolve::SubFaceRadiosityArrayName() },
    { vtkVectorRadiositySolve::IrradianceArrayName(), vtkVectorRadiositySolve::SubFaceIrradianceArrayName() }
  };
  for (const auto& names : replaced)
  {
    vtkDataArray* target = out->GetArray(names.first);
    vtkDataArray* source = fd->GetArray(names.second);
    if (!target || !source || target->GetNumberOfComponents() != 3 || source->GetNumberOfComponents() != 3)
    {
      continue;
    }
    for (vtkIdType c = 0; c < cells; ++c)
    {
      const fcr::Index piece = refined.TrianglePiece[c];
      if (piece >= 0 && piece < source->GetNumberOfTuples())
      {
        target->SetTuple(c, source->GetTuple(piece));
      }
    }
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(InputFaceIdArrayName());
  ids->SetNumberOfTuples(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    ids->SetValue(c, refined.TriangleFace[c]);
  }
  out->AddArray(ids);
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
  os << indent << "RefinedMesh: " << (this->RefinedMesh ? "On" : "Off") << "\n";
}
