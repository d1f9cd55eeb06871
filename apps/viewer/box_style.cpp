#include "box_style.h"

#include <algorithm>
#include <cstdlib>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "grabcut3d/viewer/vtk_camera.h"

namespace grabcut3d::viewer {

vtkStandardNewMacro(BoxStyle);

BoxStyle::BoxStyle() {
  band_points_->SetNumberOfPoints(4);
  vtkNew<vtkCellArray> loop;
  const vtkIdType ids[5] = {0, 1, 2, 3, 0};
  loop->InsertNextCell(5, ids);
  vtkNew<vtkPolyData> shape;
  shape->SetPoints(band_points_);
  shape->SetLines(loop);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(shape);
  band_->SetMapper(mapper);
  band_->GetProperty()->SetColor(1.0, 0.9, 0.2);
  band_->GetProperty()->SetLineWidth(2.0);
  band_->VisibilityOff();
}

BoxStyle::~BoxStyle() = default;

void BoxStyle::setOverlayRenderer(vtkRenderer* renderer) {
  renderer->AddActor2D(band_);
}

void BoxStyle::setClickMode(ClickMode mode) {
  click_mode_ = mode;
  clicking_ = false;
  if (mode != ClickMode::None) arm(false);
}

void BoxStyle::arm(bool on) {
  if (on) click_mode_ = ClickMode::None, clicking_ = false;
  armed_ = on;
  if (!on && dragging_) {
    dragging_ = false;
    band_->VisibilityOff();
  }
}

void BoxStyle::clampedEventPosition(int position[2]) {
  const int* event = this->Interactor->GetEventPosition();
  const int* size = this->Interactor->GetRenderWindow()->GetSize();
  position[0] = std::clamp(event[0], 0, size[0] - 1);
  position[1] = std::clamp(event[1], 0, size[1] - 1);
}

void BoxStyle::updateBand() {
  // Through the centres of the corner pixels.
  const double x0 = start_[0] + 0.5, y0 = start_[1] + 0.5, x1 = end_[0] + 0.5, y1 = end_[1] + 0.5;
  band_points_->SetPoint(0, x0, y0, 0.0);
  band_points_->SetPoint(1, x1, y0, 0.0);
  band_points_->SetPoint(2, x1, y1, 0.0);
  band_points_->SetPoint(3, x0, y1, 0.0);
  band_points_->Modified();
}

void BoxStyle::OnLeftButtonDown() {
  if (click_mode_ != ClickMode::None && !armed_) {
    clicking_ = true;
    clampedEventPosition(click_at_);
    return;
  }
  if (!armed_) {
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
    return;
  }
  dragging_ = true;
  clampedEventPosition(start_);
  end_[0] = start_[0];
  end_[1] = start_[1];
  updateBand();
  band_->VisibilityOn();
  this->Interactor->Render();
}

void BoxStyle::OnMouseMove() {
  if (!dragging_) {
    vtkInteractorStyleTrackballCamera::OnMouseMove();
    return;
  }
  clampedEventPosition(end_);
  updateBand();
  this->Interactor->Render();
}

void BoxStyle::OnLeftButtonUp() {
  if (clicking_) {
    clicking_ = false;
    int at[2];
    clampedEventPosition(at);
    if (std::abs(at[0] - click_at_[0]) > 3 || std::abs(at[1] - click_at_[1]) > 3) return;
    const int height = this->Interactor->GetRenderWindow()->GetSize()[1];
    // The centre of the pressed pixel.
    const Eigen::Vector2d pixel = pixelFromDisplay(click_at_[0] + 0.5, click_at_[1] + 0.5, height);
    if (on_click) on_click(pixel, click_mode_ == ClickMode::Object);
    this->Interactor->Render();
    return;
  }
  if (!dragging_) {
    vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
    return;
  }
  clampedEventPosition(end_);
  dragging_ = false;
  armed_ = false;
  band_->VisibilityOff();
  const int height = this->Interactor->GetRenderWindow()->GetSize()[1];
  const PixelRect rect = rectFromEventPositions(start_[0], start_[1], end_[0], end_[1], height);
  if (on_box) on_box(rect);
  this->Interactor->Render();
}

void BoxStyle::OnChar() {
  vtkRenderWindowInteractor* interactor = this->Interactor;
  const char key = interactor->GetKeyCode();
  if (on_key && on_key(key, interactor->GetKeySym())) return;
  if (key == 'q' || key == 'Q' || key == 'e' || key == 'E') interactor->ExitCallback();
}

void BoxStyle::OnKeyPress() {
  const char* symbol = this->Interactor->GetKeySym();
  if (symbol && std::string(symbol) == "Escape" && (armed_ || click_mode_ != ClickMode::None)) {
    arm(false);
    setClickMode(ClickMode::None);
    if (on_key) on_key(27, symbol);
    this->Interactor->Render();
  }
}

}  // namespace grabcut3d::viewer
