#pragma once

// The corrective-click protocol (docs/evaluation.md, "Corrective clicks"): after the box, a
// simulated user clicks at the centre of the largest wrongly labelled region, up to N times;
// the IoU after each click and NoC@90.

#include <functional>
#include <string>
#include <vector>

#include "eval_case.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d::eval {

/// One case under the protocol: iou[k] after k clicks (k = 0: the box alone), N + 1 entries.
struct ClickCaseRow {
  std::string scene, split, object;
  std::vector<double> iou;
  int clicks = 0;         ///< clicks made (fewer than N once nothing is wrong)
  int direct_clicks = 0;  ///< clicks on faces the box's camera does not see (given as faces)
  std::string
      kinds;  ///< per click: '+' object, '-' background; 'P', 'M' the same given as faces (direct)
  double seconds = 0;  ///< all the segmentations of the case
  std::string error;
};

/// Scores a per-face labelling of the case's scene (IoU on the suite's scoring elements).
using FaceScorer = std::function<double(const std::vector<std::uint8_t>& face_labels)>;

/// Runs the protocol on one case with `parameters` (ours, GrabCutSolver on the scene's graph,
/// the case's protocol box): the click is the face at the centre of the largest error region
/// (largestErrorCentre against the face truth: the truth itself, or for point-scored suites
/// the faces with most vertices in it), made from the box's camera at the pixel of that face's
/// centroid when the ray hits it first (clickOnNode), else given as the face.
ClickCaseRow runClickProtocol(const Case& c, const Parameters& parameters, int max_clicks,
                              const FaceScorer& score);

/// clicks.csv (a row per case), clicks.json and clicks.md: per split and for all cases, the mean
/// IoU after 0..N clicks, NoC@90 (the clicks needed to reach IoU 0.9; a case that does not
/// reach it within N counts N), how many never reach it, and how many clicks were direct.
void writeClickTables(const std::string& folder, const std::string& suite,
                      const std::vector<ClickCaseRow>& rows, int max_clicks);

}  // namespace grabcut3d::eval
