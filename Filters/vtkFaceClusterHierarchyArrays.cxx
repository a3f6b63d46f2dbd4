#include "vtkFaceClusterHierarchyArrays.h"

#include "LargeArray.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkTypeUInt64Array.h"

#include <cstring>
#include <sstream>

namespace vtkFaceClusterHierarchyArrays
{
namespace
{
constexpr int TopologyComponents = 5; // parent, first child, second child, face begin, face end
constexpr int BoxComponents = 15;     // center (3), axes as columns (9), half extents (3)

const char* const AllNames[] = { VersionName, MeshName, TopologyName, FaceOrderName, AreaName,
  NormalSumName, CentroidName, BoxName, MergeCostName };

/// A named array of the given shape. Its memory comes from fcr::AllocateLarge: at millions of
/// nodes, faulting in VTK's ordinary 4 KiB pages took 4 s of a 3M-face build's encoding.
template <typename ArrayT>
vtkNew<ArrayT> Make(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  auto* memory = static_cast<Value*>(fcr::AllocateLarge(static_cast<std::size_t>(values) * sizeof(Value)));
  array->SetArray(memory, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}

/// Finds an array of the given name, type, components and tuples, or says what is wrong.
template <typename ArrayT>
ArrayT* Find(vtkFieldData* fd, const char* name, int components, vtkIdType tuples, std::ostringstream& problem)
{
  vtkAbstractArray* found = fd->GetAbstractArray(name);
  if (!found)
  {
    problem << "the array " << name << " is missing";
    return nullptr;
  }
  ArrayT* array = ArrayT::SafeDownCast(found);
  if (!array)
  {
    vtkNew<ArrayT> expected;
    problem << "the array " << name << " has type " << found->GetClassName() << ", expected "
            << expected->GetClassName();
    return nullptr;
  }
  if (array->GetNumberOfComponents() != components || (tuples >= 0 && array->GetNumberOfTuples() != tuples))
  {
    problem << "the array " << name << " has " << array->GetNumberOfTuples() << " tuples of "
            << array->GetNumberOfComponents() << " components, expected " << tuples << " of " << components;
    return nullptr;
  }
  return array;
}
} // namespace

void Encode(const fcr::FaceClusterTree& tree, vtkFieldData* fd)
{
  Remove(fd);
  const vtkIdType n = tree.NodeCount();

  auto version = Make<vtkIntArray>(VersionName, 1, 1);
  version->SetValue(0, fcr::FaceClusterTree::Version);
  auto mesh = Make<vtkTypeUInt64Array>(MeshName, 2, 1);
  mesh->SetValue(0, static_cast<vtkTypeUInt64>(tree.FaceCount));
  mesh->SetValue(1, tree.MeshChecksum);

  auto topology = Make<vtkIdTypeArray>(TopologyName, TopologyComponents, n);
  vtkIdType* t = topology->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    t[5 * i + 0] = tree.Parent[i];
    t[5 * i + 1] = tree.FirstChild[i];
    t[5 * i + 2] = tree.SecondChild[i];
    t[5 * i + 3] = tree.FaceBegin[i];
    t[5 * i + 4] = tree.FaceEnd[i];
  }
  // The per-node geometry is stored as contiguous doubles in the tree: copy it as it lies.
  static_assert(sizeof(fcr::Vector3) == 3 * sizeof(double), "Vector3 is 3 packed doubles");
  static_assert(sizeof(fcr::OrientedBox) == BoxComponents * sizeof(double),
    "OrientedBox is center, column-major axes, half extents: 15 packed doubles");
  auto area = Make<vtkDoubleArray>(AreaName, 1, n);
  auto normalSum = Make<vtkDoubleArray>(NormalSumName, 3, n);
  auto centroid = Make<vtkDoubleArray>(CentroidName, 3, n);
  auto box = Make<vtkDoubleArray>(BoxName, BoxComponents, n);
  auto cost = Make<vtkDoubleArray>(MergeCostName, 1, n);
  std::memcpy(area->GetPointer(0), tree.Area.data(), n * sizeof(double));
  std::memcpy(normalSum->GetPointer(0), tree.NormalSum.data(), n * sizeof(fcr::Vector3));
  std::memcpy(centroid->GetPointer(0), tree.Centroid.data(), n * sizeof(fcr::Vector3));
  std::memcpy(box->GetPointer(0), tree.Box.data(), n * sizeof(fcr::OrientedBox));
  std::memcpy(cost->GetPointer(0), tree.MergeCost.data(), n * sizeof(double));
  auto order = Make<vtkIdTypeArray>(FaceOrderName, 1, tree.FaceCount);
  std::copy(tree.FaceOrder.begin(), tree.FaceOrder.end(), order->GetPointer(0));

  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ version, mesh, topology, order,
         area, normalSum, centroid, box, cost })
  {
    fd->AddArray(array);
  }
}

bool HasHierarchy(vtkFieldData* fd)
{
  return fd && fd->GetAbstractArray(VersionName) != nullptr;
}

void Remove(vtkFieldData* fd)
{
  for (const char* name : AllNames)
  {
    fd->RemoveArray(name);
  }
}

bool Decode(vtkFieldData* fd, fcr::FaceClusterTree& tree, std::string& problemText)
{
  std::ostringstream problem;
  auto fail = [&]() {
    problemText = problem.str();
    tree = fcr::FaceClusterTree();
    return false;
  };
  if (!fd || !fd->GetAbstractArray(VersionName))
  {
    problem << "the input has no face cluster hierarchy (no " << VersionName
            << " field array); apply vtkFaceClusterHierarchy first";
    return fail();
  }
  auto* version = Find<vtkIntArray>(fd, VersionName, 1, 1, problem);
  if (!version)
  {
    return fail();
  }
  if (version->GetValue(0) != fcr::FaceClusterTree::Version)
  {
    problem << "the hierarchy has version " << version->GetValue(0) << "; this build reads version "
            << fcr::FaceClusterTree::Version << " (rebuild it with vtkFaceClusterHierarchy)";
    return fail();
  }
  auto* mesh = Find<vtkTypeUInt64Array>(fd, MeshName, 2, 1, problem);
  auto* topology = mesh ? Find<vtkIdTypeArray>(fd, TopologyName, TopologyComponents, -1, problem) : nullptr;
  if (!topology)
  {
    return fail();
  }
  const vtkIdType faces = static_cast<vtkIdType>(mesh->GetValue(0));
  const vtkIdType n = topology->GetNumberOfTuples();
  if (faces < 0 || n < faces || n > 2 * faces)
  {
    problem << "the hierarchy has " << n << " nodes for " << faces << " faces";
    return fail();
  }
  auto* order = Find<vtkIdTypeArray>(fd, FaceOrderName, 1, faces, problem);
  auto* area = order ? Find<vtkDoubleArray>(fd, AreaName, 1, n, problem) : nullptr;
  auto* normalSum = area ? Find<vtkDoubleArray>(fd, NormalSumName, 3, n, problem) : nullptr;
  auto* centroid = normalSum ? Find<vtkDoubleArray>(fd, CentroidName, 3, n, problem) : nullptr;
  auto* box = centroid ? Find<vtkDoubleArray>(fd, BoxName, BoxComponents, n, problem) : nullptr;
  auto* cost = box ? Find<vtkDoubleArray>(fd, MergeCostName, 1, n, problem) : nullptr;
  if (!cost)
  {
    return fail();
  }

  tree.Resize(faces, n);
  tree.MeshChecksum = mesh->GetValue(1);
  const vtkIdType* t = topology->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    tree.Parent[i] = t[5 * i + 0];
    tree.FirstChild[i] = t[5 * i + 1];
    tree.SecondChild[i] = t[5 * i + 2];
    tree.FaceBegin[i] = t[5 * i + 3];
    tree.FaceEnd[i] = t[5 * i + 4];
    if (tree.Parent[i] == -1)
    {
      tree.Roots.push_back(i);
    }
  }
  std::memcpy(tree.Area.data(), area->GetPointer(0), n * sizeof(double));
  std::memcpy(tree.NormalSum.data(), normalSum->GetPointer(0), n * sizeof(fcr::Vector3));
  std::memcpy(tree.Centroid.data(), centroid->GetPointer(0), n * sizeof(fcr::Vector3));
  std::memcpy(tree.Box.data(), box->GetPointer(0), n * sizeof(fcr::OrientedBox));
  std::memcpy(tree.MergeCost.data(), cost->GetPointer(0), n * sizeof(double));
  std::copy(order->GetPointer(0), order->GetPointer(0) + faces, tree.FaceOrder.begin());
  const std::string structural = tree.Validate();
  if (!structural.empty())
  {
    problem << "the hierarchy arrays are inconsistent: " << structural;
    return fail();
  }
  return true;
}
bool DecodeForMesh(
  vtkFieldData* fd, const fcr::TriangleMesh& mesh, fcr::FaceClusterTree& tree, std::string& problemText)
{
  if (!Decode(fd, tree, problemText))
  {
    return false;
  }
  std::ostringstream problem;
  if (tree.FaceCount != mesh.FaceCount())
  {
    problem << "the hierarchy was built for " << tree.FaceCount << " faces but the mesh has " << mesh.FaceCount()
            << " triangles";
  }
  else if (tree.MeshChecksum != fcr::MeshChecksum(mesh))
  {
    problem << "the mesh's points or triangles changed since the hierarchy was built (checksum "
            << fcr::MeshChecksum(mesh) << ", hierarchy built for " << tree.MeshChecksum << ")";
  }
  if (!problem.str().empty())
  {
    problemText = problem.str() + "; rebuild it with vtkFaceClusterHierarchy";
    tree = fcr::FaceClusterTree();
    return false;
  }
  return true;
}
} // namespace vtkFaceClusterHierarchyArrays
