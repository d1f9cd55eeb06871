#pragma once

#include <functional>

#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>

#include "grabcut3d/box_prompt.h"

class vtkActor2D;
class vtkPoints;
class vtkRenderer;

namespace grabcut3d::viewer {

/// Trackball camera navigation plus a box mode: after arm(), a left-button drag draws a
/// rubber-band rectangle, and its release hands the rectangle (library pixels, both corner
/// pixels included) to `on_box` and leaves box mode. Keys go to `on_key` first; only q and e
/// (quit) keep VTK's meaning, VTK's other default keys (w, s, r, ...) are off.
class BoxStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static BoxStyle* New();
  vtkTypeMacro(BoxStyle, vtkInteractorStyleTrackballCamera);

  std::function<void(const PixelRect&)> on_box;
  /// Gets the key code (e.g. 'b') and the key symbol; true when it handled the key.
  std::function<bool(char, const char*)> on_key;

  /// The renderer the rubber band is drawn in.
  void setOverlayRenderer(vtkRenderer* renderer);
  void arm(bool on);
  bool armed() const { return armed_; }

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMouseMove() override;
  void OnChar() override;
  void OnKeyPress() override;

 protected:
  BoxStyle();
  ~BoxStyle() override;

 private:
  void updateBand();
  void clampedEventPosition(int position[2]);

  bool armed_ = false;
  bool dragging_ = false;
  int start_[2] = {0, 0};
  int end_[2] = {0, 0};
  vtkNew<vtkPoints> band_points_;
  vtkNew<vtkActor2D> band_;
};

}  // namespace grabcut3d::viewer
