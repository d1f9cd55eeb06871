#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "grabcut3d/algorithm/box_prompt.h"

class vtkPolyData;
class vtkRenderer;
class vtkRenderWindow;

namespace grabcut3d {

using Rgb = std::array<unsigned char, 3>;

/// The colours of a segmented scene: object faces in a strong orange, the rest in their own
/// colour (vertex colours averaged per face, or a light grey) dimmed to kDimFactor.
inline constexpr Rgb kObjectColour{255, 80, 10};
inline constexpr Rgb kSceneColour{205, 205, 205};
inline constexpr double kDimFactor = 0.5;
/// Box i is outlined in kBoxColours[i % size].
inline constexpr std::array<Rgb, 4> kBoxColours{
    {{0, 220, 255}, {255, 40, 220}, {130, 255, 40}, {255, 235, 0}}};

/// A scene mesh in a vtkRenderer (lit, with its vertex colours when it has them), coloured by a
/// segmentation, with the frustum of every box as a translucent outline: opaque edges, faintly
/// filled sides. The viewer and `grabcut3d render` both draw through it. Keeps the VTK
/// rendering headers out of this header.
class SceneView {
 public:
  /// `scene`'s Polys are the faces, in the order of the labels (polyDataFromPolygonMesh keeps
  /// the mesh's polygon order); RGB or RGBA unsigned char point scalars are its colours.
  explicit SceneView(vtkSmartPointer<vtkPolyData> scene);
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  vtkRenderer* renderer() const;
  std::int64_t numFaces() const;

  /// One label per face (non-zero: object): the object in kObjectColour, the rest dimmed. An
  /// empty vector shows the scene's own colours. Throws Error on a wrong count.
  void setLabels(const std::vector<std::uint8_t>& labels);
  /// The frusta of the boxes, each cut at its depth range or, without one, from just before the
  /// nearest scene vertex in front of its camera to the farthest one. From the box's own
  /// camera the near end of its frustum is its rectangle.
  void setBoxes(const std::vector<BoxPrompt>& boxes);

  /// Looks through `camera`: sizes `window` to its image and sets the renderer's camera.
  void viewThrough(const PinholeCamera& camera, vtkRenderWindow* window);
  /// A view of the whole scene from the front (-y) and above, +z up (the generated scenes'
  /// convention), in `window` at its current size.
  void fitView();

  /// The camera-z range [near, far] of the surface seen in `rect` (library pixels) of the
  /// window's current view, read from the z-buffer with the frusta hidden, widened on each side
  /// by `margin` times its span (at least margin / 10 times far), near clamped at 0. Renders the
  /// window. nullopt when no surface lies under the rectangle.
  std::optional<std::pair<double, double>> visibleDepthRange(vtkRenderWindow* window,
                                                             const PixelRect& rect,
                                                             double margin = 0.1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renders `window` and writes its pixels (RGB) as a PNG, atomically. Throws Error naming the
/// path when it cannot be written.
void writeWindowPNG(vtkRenderWindow* window, const std::string& path);

/// Throws Error unless an X display is set and reachable (VTK 9.1 of Debian renders through GLX
/// only, even offscreen, and aborts the process without one): the message suggests xvfb-run -a.
/// The connection it makes stays open until the process exits, so that the display keeps a
/// client (Xvfb resets when its last client leaves, and refuses connections meanwhile).
void requireDisplay();

}  // namespace grabcut3d
