// grabcut3d_bench normal-filter: the normal filter on one thread against two (issue 18's second
// core), on generated scenes, interleaved in one process.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grabcut3d::bench {

/// Times filteredNormals (64 passes, the library's sigma) on the whole face graph of a generated
/// scene of each size, with threads 1 and 2 in turn, `repeat` times each; writes the medians and
/// their ratio to out/normal_filter.md. Returns false when the two give different normals.
bool benchNormalFilter(const std::vector<std::int64_t>& faces, int repeat, const std::string& out);

}  // namespace grabcut3d::bench
