/**
 * @file vtkSelectedCellArray.h
 * @brief The cell array an algorithm's input array selection names, with its default name as a
 * fallback when nothing real was selected.
 *
 * A ParaView script that creates a filter before its input has been computed leaves the array
 * selection at a placeholder (the selection's index, "0" or "1", empty, or the domain's "None"
 * entry when the input lacks the default name; the array list is
 * filled from computed data). Then
 * the default array ("Reflectance", "Radiosity", ...) is taken if the input has it, so scripts
 * work without updating each filter first; a real name that is missing stays an error.
 */
#ifndef vtkSelectedCellArray_h
#define vtkSelectedCellArray_h

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataObject;

namespace vtkSelectedCellArray
{
/// The selected cell array of `input` (nullptr when missing or not a cell array); `name` gets
/// the name used, for messages.
vtkDataArray* Get(vtkAlgorithm* algorithm, int index, vtkDataObject* input, const char* defaultName, std::string& name);
}

#endif
