#pragma once

// Loading the suites' data into cases (docs/evaluation.md defines each protocol).

#include <functional>
#include <string>
#include <vector>

#include "eval_case.h"

namespace grabcut3d::eval {

/// Builds a Scene's graph, vertex positions and validity from its mesh (and organized cloud);
/// with per-vertex colours, the graph gets the faces' (the mean of their vertices').
void finishScene(Scene& scene, const std::vector<Eigen::Vector3f>& vertex_colours = {});

/// Folders made by `grabcut3d generate` (DIR itself, or its subfolders, holding scene.json):
/// every object with its loose box; odd seeds are the learn part, even seeds the test part.
/// Scenes are loaded one at a time and handed to `each` with their cases (so one scene is in
/// memory at a time); bad input throws grabcut3d::Error naming the file.
using SceneCallback = std::function<void(std::vector<Case>&)>;
void loadSyntheticSuite(const std::string& folder, const SceneCallback& each);

/// OSD PCDs (DIR/*.pcd; learn*.pcd the learn part): every object of every frame.
void loadOsdSuite(const std::string& folder, const SceneCallback& each);

/// PSB models (DIR/off/<id>.off, DIR/seg/<id>/<id>_<k>.seg): one case per part of the first
/// human segmentation, with every human segmentation of the model.
using PsbCallback =
    std::function<void(std::vector<Case>&, const std::vector<std::vector<std::int32_t>>&)>;
void loadPsbSuite(const std::string& folder, const PsbCallback& each);

/// The mean of points weighted by nothing; used for look-at targets.
Eigen::Vector3d meanOf(const std::vector<Eigen::Vector3d>& points);

}  // namespace grabcut3d::eval
