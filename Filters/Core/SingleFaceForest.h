#pragma once
/// @file SingleFaceForest.h
/// @brief The hierarchy of hierarchical radiosity with volume clustering (HRVC, Sillion 1995;
/// Gibson and Hubbold 1996): no face clusters at all. Every input face is a root of its own, so
/// the solver's VolumeClusterTree builds its k-d tree of volume clusters directly over the
/// faces, and below a volume cluster there are only faces and sub-faces.

#include "FaceClusterTree.h"

namespace fcr
{

/// A forest of single faces: node i is face i, every face a root. The oriented boxes are left
/// empty: the solver does not use them.
FaceClusterTree SingleFaceForest(const TriangleMesh& mesh);

} // namespace fcr
