#include "grabcut3d/viewer/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <Eigen/Core>
#include <Eigen/LU>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/viewer/vtk_camera.h"

// Last: Xlib defines macros (None, Status, ...) that clash with VTK and Eigen names.
#include <X11/Xlib.h>

namespace grabcut3d {

namespace {

Rgb dimmed(const Rgb& colour) {
  Rgb result;
  for (int c = 0; c < 3; ++c) result[c] = static_cast<unsigned char>(colour[c] * kDimFactor);
  return result;
}

void setColour(vtkActor* actor, const Rgb& colour) {
  actor->GetProperty()->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
}

/// Camera z of every scene vertex in front of `camera`: the smallest and the largest.
std::optional<std::pair<double, double>> depthExtent(vtkPoints* points,
                                                     const PinholeCamera& camera) {
  double near = std::numeric_limits<double>::infinity(), far = 0.0;
  const Eigen::Vector3d row = camera.world_to_camera.block<1, 3>(2, 0).transpose();
  const double offset = camera.world_to_camera(2, 3);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    const double z = row.dot(Eigen::Vector3d(p[0], p[1], p[2])) + offset;
    if (z <= 0.0) continue;
    near = std::min(near, z);
    far = std::max(far, z);
  }
  if (!(far > 0.0)) return std::nullopt;
  return std::make_pair(near, far);
}

}  // namespace

struct SceneView::Impl {
  vtkSmartPointer<vtkPolyData> scene;  // the input with point normals
  std::int64_t num_faces = 0;
  bool has_point_colours = false;
  std::vector<Rgb> base_colours;  // per face
  vtkNew<vtkUnsignedCharArray> face_colours;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  std::vector<vtkSmartPointer<vtkActor>> box_actors;

  void showOwnColours() {
    scene->GetCellData()->SetScalars(nullptr);
    mapper->SetScalarVisibility(has_point_colours);
    mapper->SetScalarModeToUsePointData();
    scene->Modified();
  }

  void addFrustum(const BoxPrompt& box, const Rgb& colour) {
    const PinholeCamera& camera = box.camera;
    double near = 0.0, far = 0.0;
    if (box.depth) {
      std::tie(near, far) = *box.depth;
      near = std::max(near, 1e-3 * far);
    } else {
      const auto extent = depthExtent(scene->GetPoints(), camera);
      if (!extent) return;  // nothing of the scene in front of this camera
      near = 0.9 * extent->first;
      far = extent->second;
    }
    const Eigen::Matrix4d camera_to_world = camera.world_to_camera.inverse();
    const PixelRect& r = box.rect;
    const double corners[4][2] = {
        {r.u_min, r.v_min}, {r.u_max, r.v_min}, {r.u_max, r.v_max}, {r.u_min, r.v_max}};
    vtkNew<vtkPoints> points;
    for (double z : {near, far}) {
      for (const auto& corner : corners) {
        const Eigen::Vector4d c((corner[0] - camera.cx) / camera.fx * z,
                                (corner[1] - camera.cy) / camera.fy * z, z, 1.0);
        const Eigen::Vector4d w = camera_to_world * c;
        points->InsertNextPoint(w.x(), w.y(), w.z());
      }
    }
    vtkNew<vtkCellArray> lines, sides;
    for (vtkIdType k = 0; k < 4; ++k) {
      const vtkIdType next = (k + 1) % 4;
      const vtkIdType near_edge[2] = {k, next}, far_edge[2] = {4 + k, 4 + next},
                      side_edge[2] = {k, 4 + k}, side[4] = {k, next, 4 + next, 4 + k};
      lines->InsertNextCell(2, near_edge);
      lines->InsertNextCell(2, far_edge);
      lines->InsertNextCell(2, side_edge);
      sides->InsertNextCell(4, side);
    }
    for (bool outline : {true, false}) {
      vtkNew<vtkPolyData> shape;
      shape->SetPoints(points);
      if (outline) {
        shape->SetLines(lines);
      } else {
        shape->SetPolys(sides);
      }
      vtkNew<vtkPolyDataMapper> box_mapper;
      box_mapper->SetInputData(shape);
      auto box_actor = vtkSmartPointer<vtkActor>::New();
      box_actor->SetMapper(box_mapper);
      setColour(box_actor, colour);
      box_actor->GetProperty()->LightingOff();
      box_actor->GetProperty()->SetLineWidth(2.0);
      box_actor->GetProperty()->SetOpacity(outline ? 1.0 : 0.12);
      box_actor->PickableOff();
      renderer->AddActor(box_actor);
      box_actors.push_back(box_actor);
    }
  }
};

SceneView::SceneView(vtkSmartPointer<vtkPolyData> scene) : impl_(std::make_unique<Impl>()) {
  if (!scene || !scene->GetPoints() || scene->GetNumberOfPolys() == 0) {
    throw Error("scene view: the scene has no faces");
  }
  if (scene->GetNumberOfPolys() != scene->GetNumberOfCells()) {
    throw Error("scene view: the scene has cells that are not polygons");
  }
  vtkNew<vtkPolyDataNormals> normals;  // smooth shading; keeps points and cell order
  normals->SetInputData(scene);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  impl_->scene = normals->GetOutput();
  impl_->num_faces = impl_->scene->GetNumberOfPolys();

  auto* colours = vtkUnsignedCharArray::SafeDownCast(scene->GetPointData()->GetScalars());
  impl_->has_point_colours =
      colours && (colours->GetNumberOfComponents() == 3 || colours->GetNumberOfComponents() == 4);
  impl_->base_colours.assign(impl_->num_faces, kSceneColour);
  if (impl_->has_point_colours) {
    vtkCellArray* polys = impl_->scene->GetPolys();
    const int components = colours->GetNumberOfComponents();
    vtkIdType face = 0, size = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++face) {
      double sum[3] = {0, 0, 0};
      for (vtkIdType k = 0; k < size; ++k)
        for (int c = 0; c < 3; ++c) sum[c] += colours->GetValue(ids[k] * components + c);
      for (int c = 0; c < 3; ++c)
        impl_->base_colours[face][c] = static_cast<unsigned char>(std::lround(sum[c] / size));
    }
  }
  impl_->face_colours->SetName("grabcut3d_face_colours");
  impl_->face_colours->SetNumberOfComponents(3);

  impl_->mapper->SetInputData(impl_->scene);
  impl_->mapper->SetColorModeToDirectScalars();
  impl_->actor->SetMapper(impl_->mapper);
  setColour(impl_->actor, kSceneColour);
  impl_->actor->GetProperty()->SetInterpolationToPhong();
  impl_->actor->GetProperty()->SetAmbient(0.15);
  impl_->actor->GetProperty()->SetDiffuse(0.85);
  impl_->showOwnColours();
  impl_->renderer->AddActor(impl_->actor);
  impl_->renderer->SetBackground(0.11, 0.12, 0.15);
}

SceneView::~SceneView() = default;

vtkRenderer* SceneView::renderer() const {
  return impl_->renderer;
}

std::int64_t SceneView::numFaces() const {
  return impl_->num_faces;
}

void SceneView::setLabels(const std::vector<std::uint8_t>& labels) {
  if (labels.empty()) {
    impl_->showOwnColours();
    return;
  }
  if (static_cast<std::int64_t>(labels.size()) != impl_->num_faces) {
    throw Error("scene view: " + std::to_string(labels.size()) + " labels for " +
                std::to_string(impl_->num_faces) + " faces");
  }
  vtkUnsignedCharArray* colours = impl_->face_colours;
  colours->SetNumberOfTuples(impl_->num_faces);
  for (std::int64_t f = 0; f < impl_->num_faces; ++f) {
    const Rgb colour = labels[f] ? kObjectColour : dimmed(impl_->base_colours[f]);
    colours->SetTypedTuple(f, colour.data());
  }
  colours->Modified();
  impl_->scene->GetCellData()->SetScalars(colours);
  impl_->mapper->ScalarVisibilityOn();
  impl_->mapper->SetScalarModeToUseCellData();
  impl_->scene->Modified();
}

void SceneView::setBoxes(const std::vector<BoxPrompt>& boxes) {
  for (const auto& actor : impl_->box_actors) impl_->renderer->RemoveActor(actor);
  impl_->box_actors.clear();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    impl_->addFrustum(boxes[i], kBoxColours[i % kBoxColours.size()]);
  }
}

void SceneView::viewThrough(const PinholeCamera& camera, vtkRenderWindow* window) {
  window->SetSize(camera.width, camera.height);
  double bounds[6];
  impl_->scene->GetBounds(bounds);
  const Eigen::Vector3d centre(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                               0.5 * (bounds[4] + bounds[5]));
  const double depth = camera.toCamera(centre).z();
  applyPinholeToVtkCamera(camera, impl_->renderer->GetActiveCamera(), depth > 0.0 ? depth : 1.0);
  impl_->renderer->ResetCameraClippingRange();
}

void SceneView::fitView() {
  double bounds[6];
  impl_->scene->GetBounds(bounds);
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  camera->SetParallelProjection(false);
  camera->SetUserTransform(nullptr);
  camera->SetWindowCenter(0.0, 0.0);
  camera->SetViewAngle(30.0);
  const double centre[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                            0.5 * (bounds[4] + bounds[5])};
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - 1.0, centre[2] + 0.8);
  camera->SetViewUp(0.0, 0.0, 1.0);
  impl_->renderer->ResetCamera(bounds);
  camera->Dolly(1.25);
  impl_->renderer->ResetCameraClippingRange();
}

std::optional<std::pair<double, double>> SceneView::visibleDepthRange(vtkRenderWindow* window,
                                                                      const PixelRect& rect,
                                                                      double margin) {
  const int width = window->GetSize()[0], height = window->GetSize()[1];
  const int i0 = std::max(0, static_cast<int>(std::ceil(rect.u_min)));
  const int i1 = std::min(width - 1, static_cast<int>(std::floor(rect.u_max)));
  const int j0 = std::max(0, height - 1 - static_cast<int>(std::floor(rect.v_max)));
  const int j1 = std::min(height - 1, height - 1 - static_cast<int>(std::ceil(rect.v_min)));
  if (i0 > i1 || j0 > j1) return std::nullopt;

  for (const auto& actor : impl_->box_actors) actor->VisibilityOff();
  window->Render();
  vtkNew<vtkFloatArray> zbuffer;
  window->GetZbufferData(i0, j0, i1, j1, zbuffer);
  for (const auto& actor : impl_->box_actors) actor->VisibilityOn();

  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  vtkMatrix4x4* projection =
      camera->GetProjectionTransformMatrix(static_cast<double>(width) / height, -1.0, 1.0);
  const double w = -projection->GetElement(3, 2);
  const double p22 = projection->GetElement(2, 2) / w, p23 = projection->GetElement(2, 3) / w;
  double near = std::numeric_limits<double>::infinity(), far = 0.0;
  for (vtkIdType k = 0; k < zbuffer->GetNumberOfValues(); ++k) {
    const double value = zbuffer->GetValue(k);
    if (!(value < 1.0)) continue;  // background
    const double depth = p23 / ((2.0 * value - 1.0) + p22);
    near = std::min(near, depth);
    far = std::max(far, depth);
  }
  if (!(far > 0.0)) return std::nullopt;
  const double widen = std::max(margin * (far - near), 0.1 * margin * far);
  return std::make_pair(std::max(0.0, near - widen), far + widen);
}

void writeWindowPNG(vtkRenderWindow* window, const std::string& path) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  writeFileAtomically(path, [&](const std::string& temporary_path) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temporary_path.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0) throw Error(path + ": cannot write the PNG image");
  });
}

void requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  const std::string advice =
      "VTK 9.1 of Debian renders through GLX, even offscreen: run it under xvfb-run -a";
  if (!display || !*display) throw Error("no X display (DISPLAY is not set); " + advice);
  // VTK aborts the process when it cannot connect: try first, and fail with a message. The
  // connection stays open for the process: were it the display's only client, its close would
  // make Xvfb reset, and VTK's own connection, made a few milliseconds later, would be refused
  // during the reset (ECONNRESET: "bad X server connection", abort, or a crash in XSync; seen in
  // about 1 of 6 runs of the viewer and of render under xvfb-run -a).
  static Display* connection = nullptr;
  if (connection) return;
  connection = XOpenDisplay(nullptr);
  if (!connection) {
    throw Error("cannot connect to the X display '" + std::string(display) + "'; " + advice);
  }
}

}  // namespace grabcut3d
