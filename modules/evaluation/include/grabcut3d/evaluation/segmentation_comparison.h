#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {

/// The Princeton benchmark's measures (Chen et al. 2009) of one face segmentation against a
/// set of ground truths, each averaged over the ground truths (as the benchmark does), plus
/// the SHREC'12 3D-PRI and 3D-NPRI. Hamming and consistency errors weigh faces by area; the
/// Rand indices count face pairs. Cut discrepancy is averaged over the ground truths where it
/// is defined (cut_discrepancy_defined of them; NaN when none).
struct SegmentationComparison {
  double rand_index = 0;  ///< mean RI (1 = same partition); Chen et al. plot 1 - RI
  double pri = 0;         ///< 3D-PRI (equal to rand_index: PRI is the mean RI)
  double npri = 0;        ///< 3D-NPRI, baseline from the ground truths themselves
  double cut_discrepancy = 0;
  int cut_discrepancy_defined = 0;
  double hamming = 0, hamming_rm = 0, hamming_rf = 0;
  double gce = 0, lce = 0;
};

/// `areas` has one area per face. Throws grabcut3d::Error for no ground truth or sizes that do
/// not match the mesh.
SegmentationComparison compareSegmentation(
    const MeshArrays& mesh, const std::vector<double>& areas,
    const std::vector<std::int32_t>& segmentation,
    const std::vector<std::vector<std::int32_t>>& ground_truths);

}  // namespace grabcut3d
