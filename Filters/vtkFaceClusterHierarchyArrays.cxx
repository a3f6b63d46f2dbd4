#include "vtkFaceClusterHierarchyArrays.h"

#include "FaceClusterTreeDecoding.h"
#include "vtkLargeArray.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTypeUInt64Array.h"

#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <type_traits>
#include <vector>

namespace vtkFaceClusterHierarchyArrays
{
namespace
{
using fcr::BoxComponents;
using fcr::TopologyComponents;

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
/// An integer array's values as int64: the array's own memory when it is vtkIdType (64-bit
/// here), else a converted copy.
struct IntegerValues
{
  std::vector<std::int64_t> Copy;
  fcr::ValueSpan<std::int64_t> Values;
  std::uint64_t Checksum = 0; ///< the second value exactly, for the unsigned mesh checksum
};

template <typename T>
bool FitsInt64(T value)
{
  return !std::is_unsigned<T>::value ||
    static_cast<std::uint64_t>(value) <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
}

bool ReadIntegers(vtkFieldData* fd, const char* name, int components, IntegerValues& out, std::ostringstream& problem)
{
  vtkAbstractArray* found = fd->GetAbstractArray(name);
  vtkDataArray* array = vtkDataArray::SafeDownCast(found);
  if (!found)
  {
    problem << "the array " << name << " is missing";
    return false;
  }
  const int type = found->GetDataType();
  if (!array || type == VTK_FLOAT || type == VTK_DOUBLE || type == VTK_BIT)
  {
    problem << "the array " << name << " has type " << found->GetClassName() << ", expected an integer array";
    return false;
  }
  if (array->GetNumberOfComponents() != components)
  {
    problem << "the array " << name << " has " << array->GetNumberOfComponents() << " components, expected "
            << components;
    return false;
  }
  const std::size_t size = static_cast<std::size_t>(array->GetNumberOfValues());
  static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "this VTK has 64-bit ids");
  // SafeDownCast, not FastDownCast: the latter also "casts" vtkTypeInt64Array, a distinct class
  // (undefined behaviour, reported by UBSan).
  if (auto* ids = vtkIdTypeArray::SafeDownCast(array))
  {
    out.Values = { reinterpret_cast<const std::int64_t*>(ids->GetPointer(0)), size };
    out.Checksum = size >= 2 ? static_cast<std::uint64_t>(out.Values.Data[1]) : 0;
  }
  else
  {
    out.Copy.resize(size);
    switch (type)
    {
      vtkTemplateMacro(
        {
          const auto* values = static_cast<const VTK_TT*>(array->GetVoidPointer(0));
          std::size_t beyond = 0;
          for (std::size_t i = 0; i < size; ++i)
          {
            beyond += FitsInt64(values[i]) ? 0 : 1;
            out.Copy[i] = static_cast<std::int64_t>(values[i]);
          }
          out.Checksum = size >= 2 ? static_cast<std::uint64_t>(values[1]) : 0;
          // The mesh checksum is the one value that may use all 64 bits unsigned.
          if (beyond > (std::strcmp(name, MeshName) == 0 && size >= 2 && !FitsInt64(values[1]) ? 1 : 0))
          {
            problem << "the array " << name << " has " << beyond << " of " << size
                    << " values beyond the 64-bit signed range";
            return false;
          }
        });
      default:
        problem << "the array " << name << " has type " << found->GetClassName() << ", expected an integer array";
        return false;
    }
    out.Values = { out.Copy.data(), size };
  }
  return true;
}
/// The arrays' checksum as written, when there is one: a single 64-bit integer of any signedness
/// (a file read back may hold it as another 64-bit integer type). Anything else: none, and the
/// arrays are checked in full.
bool ReadChecksum(vtkFieldData* fd, std::uint64_t& checksum)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(fd->GetAbstractArray(ChecksumName));
  if (!array || array->GetNumberOfValues() != 1 || array->GetDataTypeSize() != 8)
  {
    return false;
  }
  switch (array->GetDataType())
  {
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      std::memcpy(&checksum, array->GetVoidPointer(0), sizeof checksum);
      return true;
    default:
      return false;
  }
}
} // namespace

void Encode(const fcr::FaceClusterTree& tree, vtkFieldData* fd)
{
  Remove(fd);
  const vtkIdType n = tree.NodeCount();

  auto version = vtkLargeArray::New<vtkIntArray>(VersionName, 1, 1);
  version->SetValue(0, fcr::FaceClusterTree::Version);
  auto mesh = vtkLargeArray::New<vtkTypeUInt64Array>(MeshName, 2, 1);
  mesh->SetValue(0, static_cast<vtkTypeUInt64>(tree.FaceCount));
  mesh->SetValue(1, tree.MeshChecksum);

  auto topology = vtkLargeArray::New<vtkIdTypeArray>(TopologyName, TopologyComponents, n, true);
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
  auto area = vtkLargeArray::New<vtkDoubleArray>(AreaName, 1, n, true);
  auto normalSum = vtkLargeArray::New<vtkDoubleArray>(NormalSumName, 3, n, true);
  auto centroid = vtkLargeArray::New<vtkDoubleArray>(CentroidName, 3, n, true);
  auto box = vtkLargeArray::New<vtkDoubleArray>(BoxName, BoxComponents, n, true);
  auto cost = vtkLargeArray::New<vtkDoubleArray>(MergeCostName, 1, n, true);
  std::memcpy(area->GetPointer(0), tree.Area.data(), n * sizeof(double));
  std::memcpy(normalSum->GetPointer(0), tree.NormalSum.data(), n * sizeof(fcr::Vector3));
  std::memcpy(centroid->GetPointer(0), tree.Centroid.data(), n * sizeof(fcr::Vector3));
  std::memcpy(box->GetPointer(0), tree.Box.data(), n * sizeof(fcr::OrientedBox));
  std::memcpy(cost->GetPointer(0), tree.MergeCost.data(), n * sizeof(double));
  auto order = vtkLargeArray::New<vtkIdTypeArray>(FaceOrderName, 1, tree.FaceCount, true);
  std::copy(tree.FaceOrder.begin(), tree.FaceOrder.end(), order->GetPointer(0));

  // The checksum of what was written: a solve that finds it unchanged need not check the
  // arrays node by node.
  fcr::FaceClusterTreeArrays written;
  written.Version = fcr::FaceClusterTree::Version;
  written.FaceCount = static_cast<std::uint64_t>(tree.FaceCount);
  written.MeshChecksum = tree.MeshChecksum;
  written.Topology = { reinterpret_cast<const std::int64_t*>(t), static_cast<std::size_t>(topology->GetNumberOfValues()) };
  written.FaceOrder = { reinterpret_cast<const std::int64_t*>(order->GetPointer(0)), static_cast<std::size_t>(order->GetNumberOfValues()) };
  const auto values = [](vtkDoubleArray* array) {
    return fcr::ValueSpan<double>{ array->GetPointer(0), static_cast<std::size_t>(array->GetNumberOfValues()) };
  };
  written.Area = values(area);
  written.NormalSum = values(normalSum);
  written.Centroid = values(centroid);
  written.Box = values(box);
  written.MergeCost = values(cost);
  auto checksum = vtkLargeArray::New<vtkTypeUInt64Array>(ChecksumName, 1, 1);
  checksum->SetValue(0, fcr::HierarchyChecksum(written));

  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ version, mesh, topology, order,
         area, normalSum, centroid, box, cost, checksum })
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

bool Decode(
  vtkFieldData* fd, fcr::FaceClusterTree& tree, std::string& problemText, fcr::DecodedGeometry keep, bool* asWritten)
{
  if (asWritten)
  {
    *asWritten = false;
  }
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
  // Ids may come back as 32- or 64-bit integers of any VTK array type (a file written elsewhere,
  // an array made in numpy); geometry must be double, as written.
  IntegerValues version, mesh, topology, order;
  if (!ReadIntegers(fd, VersionName, 1, version, problem) || !ReadIntegers(fd, MeshName, 2, mesh, problem) ||
    !ReadIntegers(fd, TopologyName, fcr::TopologyComponents, topology, problem) ||
    !ReadIntegers(fd, FaceOrderName, 1, order, problem))
  {
    return fail();
  }
  if (version.Values.Size != 1 || mesh.Values.Size != 2)
  {
    problem << "the array " << (version.Values.Size != 1 ? VersionName : MeshName) << " has "
            << (version.Values.Size != 1 ? version.Values.Size : mesh.Values.Size / 2) << " tuples, expected 1";
    return fail();
  }
  fcr::FaceClusterTreeArrays arrays;
  arrays.HasChecksum = ReadChecksum(fd, arrays.Checksum);
  arrays.Version = version.Values.Data[0];
  arrays.FaceCount = static_cast<std::uint64_t>(mesh.Values.Data[0]);
  arrays.MeshChecksum = mesh.Checksum;
  arrays.Topology = topology.Values;
  arrays.FaceOrder = order.Values;
  const struct
  {
    const char* Name;
    int Components;
    fcr::ValueSpan<double>* Values;
  } reals[] = { { AreaName, 1, &arrays.Area }, { NormalSumName, 3, &arrays.NormalSum },
    { CentroidName, 3, &arrays.Centroid }, { BoxName, fcr::BoxComponents, &arrays.Box },
    { MergeCostName, 1, &arrays.MergeCost } };
  for (const auto& real : reals)
  {
    vtkDoubleArray* array = Find<vtkDoubleArray>(fd, real.Name, real.Components, -1, problem);
    if (!array)
    {
      return fail();
    }
    *real.Values = { array->GetPointer(0), static_cast<std::size_t>(array->GetNumberOfValues()) };
  }
  // A tree for solving views the arrays (and the integer copies made above), which it keeps
  // alive: the input's own arrays are not copied.
  std::shared_ptr<const void> keepAlive;
  if (keep == fcr::DecodedGeometry::ForSolving)
  {
    struct Kept
    {
      IntegerValues Topology, FaceOrder; // their copies, where the ids were not 64-bit
      std::vector<vtkSmartPointer<vtkAbstractArray>> Arrays;
    };
    auto kept = std::make_shared<Kept>();
    kept->Topology = std::move(topology);
    kept->FaceOrder = std::move(order);
    for (const char* name : { TopologyName, FaceOrderName, AreaName, NormalSumName, CentroidName })
    {
      kept->Arrays.emplace_back(fd->GetAbstractArray(name));
    }
    keepAlive = std::move(kept);
  }
  const std::string invalid = fcr::DecodeFaceClusterTree(arrays, tree, keep, std::move(keepAlive), asWritten);
  if (!invalid.empty())
  {
    problem << invalid;
    return fail();
  }
  return true;
}

bool DecodeForMesh(
  vtkFieldData* fd, const fcr::TriangleMesh& mesh, fcr::FaceClusterTree& tree, std::string& problemText)
{
  bool asWritten = false;
  return Decode(fd, tree, problemText, fcr::DecodedGeometry::All, &asWritten) &&
    CheckForMesh(fd, mesh, tree, problemText, asWritten);
}

bool CheckForMesh(
  vtkFieldData* fd, const fcr::TriangleMesh& mesh, fcr::FaceClusterTree& tree, std::string& problemText, bool asWritten)
{
  // A tree decoded for solving has no boxes of its own: Decode checked the array's shape.
  vtkDoubleArray* boxes = tree.Box.empty() ? vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(BoxName)) : nullptr;
  const std::string problem = fcr::CheckFaceClusterTreeMesh(
    tree, mesh, boxes ? reinterpret_cast<const fcr::OrientedBox*>(boxes->GetPointer(0)) : nullptr, asWritten);
  if (!problem.empty())
  {
    problemText = problem + "; rebuild it with vtkFaceClusterHierarchy";
    tree = fcr::FaceClusterTree();
    return false;
  }
  return true;
}
} // namespace vtkFaceClusterHierarchyArrays
