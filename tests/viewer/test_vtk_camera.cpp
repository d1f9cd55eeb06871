// The vtkCamera <-> pinhole conversion agrees with VTK's own world-to-display transform.

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/viewer/vtk_camera.h"

namespace grabcut3d {
namespace {

/// The library pixel VTK draws a world point at (vtkRenderer::WorldToDisplay, then the
/// documented display -> pixel convention).
Eigen::Vector2d vtkPixel(vtkRenderer* renderer, const Eigen::Vector3d& world, int height) {
  renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer->WorldToDisplay();
  const double* display = renderer->GetDisplayPoint();
  return pixelFromDisplay(display[0], display[1], height);
}

/// A random world point that `pinhole` sees inside (or a little outside) its image.
Eigen::Vector3d pointInView(const PinholeCamera& pinhole, std::mt19937& random) {
  std::uniform_real_distribution<double> u(-0.2 * pinhole.width, 1.2 * pinhole.width);
  std::uniform_real_distribution<double> v(-0.2 * pinhole.height, 1.2 * pinhole.height);
  std::uniform_real_distribution<double> depth(0.05, 50.0);
  const double z = depth(random);
  const Eigen::Vector4d camera_point((u(random) - pinhole.cx) / pinhole.fx * z,
                                     (v(random) - pinhole.cy) / pinhole.fy * z, z, 1.0);
  return (pinhole.world_to_camera.inverse() * camera_point).head<3>();
}

struct Window {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  Window(int width, int height) {
    window->AddRenderer(renderer);
    window->SetSize(width, height);
  }
};

TEST(VtkCamera, RandomVtkCamerasProjectLikeVtkWithinHalfAPixel) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0), angle(5.0, 120.0),
      centre(-0.4, 0.4);
  std::uniform_int_distribution<int> size(64, 1600);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int width = size(random), height = size(random);
    Window view(width, height);
    vtkCamera* camera = view.renderer->GetActiveCamera();
    const Eigen::Vector3d position(coordinate(random), coordinate(random), coordinate(random));
    Eigen::Vector3d focal(coordinate(random), coordinate(random), coordinate(random));
    if ((focal - position).norm() < 0.5) focal = position + Eigen::Vector3d(1, 0, 0);
    camera->SetPosition(position.data());
    camera->SetFocalPoint(focal.data());
    camera->SetViewUp(coordinate(random), coordinate(random), coordinate(random));
    camera->OrthogonalizeViewUp();
    camera->SetViewAngle(angle(random));
    camera->SetUseHorizontalViewAngle(trial % 4 == 1);
    if (trial % 3 == 2) camera->SetWindowCenter(centre(random), centre(random));
    if (trial % 5 == 3) camera->Roll(coordinate(random) * 30.0);
    view.renderer->ResetCameraClippingRange(-100, 100, -100, 100, -100, 100);

    const PinholeCamera pinhole = pinholeFromVtkCamera(camera, width, height);
    EXPECT_NEAR(pinhole.fx, pinhole.fy, 1e-9 * pinhole.fy);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d world = pointInView(pinhole, random);
      const Eigen::Vector2d ours = pinhole.project(pinhole.toCamera(world));
      const Eigen::Vector2d theirs = vtkPixel(view.renderer, world, height);
      const double error = (ours - theirs).norm();
      worst = std::max(worst, error);
      ASSERT_LT(error, 0.5) << "trial " << trial << ", point " << k;
    }
  }
  EXPECT_LT(worst, 1e-6) << "the conventions agree exactly, up to rounding";
}

TEST(VtkCamera, PinholeAppliedToVtkProjectsLikeThePinholeAndReadsBack) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), focal(200.0, 1500.0), stretch(0.8, 1.25),
      shift(-60.0, 60.0);
  std::uniform_int_distribution<int> size(100, 1400);
  for (int trial = 0; trial < 100; ++trial) {
    PinholeCamera pinhole;
    pinhole.width = size(random);
    pinhole.height = size(random);
    pinhole.fy = focal(random);
    pinhole.fx = trial % 2 ? pinhole.fy * stretch(random) : pinhole.fy;
    pinhole.cx = pinhole.width / 2.0 - 0.5 + (trial % 3 ? shift(random) : 0.0);
    pinhole.cy = pinhole.height / 2.0 - 0.5 + (trial % 3 ? shift(random) : 0.0);
    const Eigen::Quaterniond rotation =
        Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    pinhole.world_to_camera.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
    pinhole.world_to_camera.topRightCorner<3, 1>() =
        Eigen::Vector3d(unit(random), unit(random), unit(random)) * 5.0;

    Window view(pinhole.width, pinhole.height);
    vtkCamera* camera = view.renderer->GetActiveCamera();
    applyPinholeToVtkCamera(pinhole, camera, 2.0);
    view.renderer->ResetCameraClippingRange(-100, 100, -100, 100, -100, 100);
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector3d world = pointInView(pinhole, random);
      const Eigen::Vector2d ours = pinhole.project(pinhole.toCamera(world));
      ASSERT_LT((ours - vtkPixel(view.renderer, world, pinhole.height)).norm(), 1e-6)
          << "trial " << trial;
    }
    const PinholeCamera back = pinholeFromVtkCamera(camera, pinhole.width, pinhole.height);
    EXPECT_NEAR(back.fx, pinhole.fx, 1e-9 * pinhole.fx);
    EXPECT_NEAR(back.fy, pinhole.fy, 1e-9 * pinhole.fy);
    EXPECT_NEAR(back.cx, pinhole.cx, 1e-8);
    EXPECT_NEAR(back.cy, pinhole.cy, 1e-8);
    EXPECT_LT((back.world_to_camera - pinhole.world_to_camera).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(VtkCamera, EventPositionsBecomeLibraryPixels) {
  // VTK counts rows from the bottom; the library's v counts them from the top.
  const PixelRect rect = rectFromEventPositions(300, 10, 100, 400, 480);
  EXPECT_EQ(rect.u_min, 100);
  EXPECT_EQ(rect.u_max, 300);
  EXPECT_EQ(rect.v_min, 480 - 1 - 400);
  EXPECT_EQ(rect.v_max, 480 - 1 - 10);
  // The centre of the bottom-left pixel.
  EXPECT_EQ(pixelFromDisplay(0.5, 0.5, 480), Eigen::Vector2d(0.0, 479.0));
  EXPECT_EQ(displayFromPixel(Eigen::Vector2d(0.0, 479.0), 480), Eigen::Vector2d(0.5, 0.5));
}

TEST(VtkCamera, BoxPromptCarriesTheRectangleAndTheCamera) {
  Window view(640, 480);
  vtkCamera* camera = view.renderer->GetActiveCamera();
  const PixelRect rect{10, 20, 300, 400};
  const BoxPrompt box = boxPromptFromVtkCamera(camera, 640, 480, rect);
  EXPECT_EQ(box.rect.u_min, 10);
  EXPECT_EQ(box.rect.v_max, 400);
  EXPECT_FALSE(box.depth);
  EXPECT_EQ(box.camera.width, 640);
  EXPECT_NEAR(box.camera.cx, 319.5, 1e-9);
  EXPECT_NEAR(box.camera.cy, 239.5, 1e-9);
  // VTK's default camera: at (0, 0, 1) looking down -z, 30 degrees vertical view angle.
  EXPECT_NEAR(box.camera.fy, 240.0 / std::tan(15.0 * M_PI / 180.0), 1e-9);
  EXPECT_LT((box.camera.centre() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_NO_THROW(validateBoxPrompt(box));
}

TEST(VtkCamera, RejectsWhatIsNotAPinhole) {
  Window view(640, 480);
  vtkCamera* camera = view.renderer->GetActiveCamera();
  EXPECT_THROW(pinholeFromVtkCamera(camera, 0, 480), Error);
  camera->ParallelProjectionOn();
  EXPECT_THROW(pinholeFromVtkCamera(camera, 640, 480), Error);
  PinholeCamera mirrored;
  mirrored.world_to_camera(0, 0) = -1.0;  // a reflection: no VTK camera does that
  EXPECT_THROW(applyPinholeToVtkCamera(mirrored, camera), Error);
  PinholeCamera scaled;
  scaled.world_to_camera(1, 1) = 2.0;
  EXPECT_THROW(applyPinholeToVtkCamera(scaled, camera), Error);
  EXPECT_THROW(applyPinholeToVtkCamera(PinholeCamera{}, camera, 0.0), Error);
}

}  // namespace
}  // namespace grabcut3d
