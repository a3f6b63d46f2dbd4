#include "vtkSelectedCellArray.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"

vtkDataArray* vtkSelectedCellArray::Get(
  vtkAlgorithm* algorithm, int index, vtkDataObject* input, const char* defaultName, std::string& name)
{
  vtkInformation* info = algorithm->GetInputArrayInformation(index);
  const char* selected = info ? info->Get(vtkDataObject::FIELD_NAME()) : nullptr;
  name = selected ? selected : defaultName;
  vtkDataSet* data = vtkDataSet::SafeDownCast(input);
  const bool cells = info && info->Has(vtkDataObject::FIELD_ASSOCIATION()) &&
    info->Get(vtkDataObject::FIELD_ASSOCIATION()) == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (data && cells && selected)
  {
    if (vtkDataArray* array = data->GetCellData()->GetArray(selected))
    {
      return array;
    }
  }
  // ParaView leaves the selection's own index there ("0", "1") when it had no arrays to offer,
  // and the domain's "None" entry when the input has none of the default name (the plugin asks
  // for it so that ParaView does not select an unrelated array in its place).
  const bool placeholder = name.empty() || name == std::to_string(index) || name == "None";
  if (placeholder)
  {
    name = defaultName;
    return data ? data->GetCellData()->GetArray(defaultName) : nullptr;
  }
  return nullptr;
}
