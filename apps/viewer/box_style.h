#pragma once

#include <functional>

#include <Eigen/Core>

#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>

#include "grabcut3d/algorithm/box_prompt.h"

class vtkActor2D;
class vtkPoints;
class vtkRenderer;

namespace grabcut3d::viewer {

/// Trackball camera navigation plus a box mode: after arm(), a left-button drag draws a
/// rubber-band rectangle, and its release hands the rectangle (library pixels, both corner
/// pixels included) to `on_box` and leaves box mode. In a click mode (setClickMode) each left
/// click (press and release within 3 pixels) hands its library pixel to `on_click`, with
/// whether the mode marks the object; the mode stays until it is set back to None (the middle
/// button and the wheel still navigate). Keys go to `on_key` first; only q and e (quit) keep
/// VTK's meaning, VTK's other default keys (w, s, r, ...) are off.
class BoxStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static BoxStyle* New();
  vtkTypeMacro(BoxStyle, vtkInteractorStyleTrackballCamera);

  enum class ClickMode { None, Object, Background };

  std::function<void(const PixelRect&)> on_box;
  std::function<void(const Eigen::Vector2d&, bool object)> on_click;
  /// Gets the key code (e.g. 'b') and the key symbol; true when it handled the key.
  std::function<bool(char, const char*)> on_key;

  /// The renderer the rubber band is drawn in.
  void setOverlayRenderer(vtkRenderer* renderer);
  void arm(bool on);
  bool armed() const { return armed_; }
  void setClickMode(ClickMode mode);
  ClickMode clickMode() const { return click_mode_; }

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
  ClickMode click_mode_ = ClickMode::None;
  bool clicking_ = false;
  int click_at_[2] = {0, 0};
  bool dragging_ = false;
  int start_[2] = {0, 0};
  int end_[2] = {0, 0};
  vtkNew<vtkPoints> band_points_;
  vtkNew<vtkActor2D> band_;
};

}  // namespace grabcut3d::viewer
