// grabcut3d_viewer and grabcut3d render run as a user runs them, under an X display (ctest runs
// this under xvfb-run): a replayed rubber-band drag extracts an object of a generated scene and
// saves a prompt that `grabcut3d segment` reproduces; screenshots show the object in its colour
// where its faces project, and the box outline on the rectangle.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCellLocator.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPolyData.h>

#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/cloud/oni_recording.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_frame.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "grabcut3d/viewer/scene_view.h"

namespace grabcut3d {
namespace {

const std::string kViewer = GRABCUT3D_VIEWER_EXE;
const std::string kCli = GRABCUT3D_CLI_EXE;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool exists(const std::string& path) {
  return ::access(path.c_str(), F_OK) == 0;
}

/// Runs a shell command with stdout and stderr into `log`; its exit status.
int run(const std::string& command, const std::string& log) {
  const int status = std::system((command + " > '" + log + "' 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A generated scene (3 objects, back wall) in a fresh folder, written as the CLI reads it.
class ViewerApps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char pattern[] = "/tmp/grabcut3d_viewer_test_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    folder_ = pattern;
    SyntheticSceneSpec spec;
    spec.target_faces = 30000;
    spec.num_objects = 3;
    spec.seed = 4;
    spec.noise = 0.1;
    scene_ = new SyntheticScene(generateSyntheticScene(spec));
    saveMeshPLY(folder_ + "/scene.ply", polygonMeshFromArrays(scene_->mesh));
    writePrompt(folder_ + "/object_1.prompt.json", {scene_->objects[0].loose_box});
  }
  static void TearDownTestSuite() {
    delete scene_;
    if (::testing::UnitTest::GetInstance()->Passed()) {
      std::system(("rm -rf '" + folder_ + "'").c_str());
    }
  }

  static std::vector<std::uint8_t> truthOf(int object) {
    std::vector<std::uint8_t> mask(scene_->face_labels.size());
    for (std::size_t f = 0; f < mask.size(); ++f) mask[f] = scene_->face_labels[f] == object;
    return mask;
  }
  static std::vector<std::uint8_t> readMask(const std::string& path) {
    const std::vector<std::int32_t> labels = readLabels(path, scene_->mesh.numFaces());
    return std::vector<std::uint8_t>(labels.begin(), labels.end());
  }

  /// Replays OUT/events.log in the viewer on the scene, seen through object 1's box, saving
  /// into OUT; the viewer's output goes to OUT/viewer.log. Its exit status.
  static int replayInViewer(const std::string& out, const std::string& options = "") {
    return run(kViewer + " '" + folder_ + "/scene.ply' --view '" + folder_ +
                   "/object_1.prompt.json' --replay '" + out + "/events.log' --out '" + out + "' " +
                   options + " --exit",
               out + "/viewer.log");
  }
  /// `grabcut3d segment` with the prompt the viewer saved in OUT gives the very same labels file
  /// (its output: OUT/cli.log).
  static void expectTheCliReproducesTheSavedLabels(const std::string& out) {
    ASSERT_EQ(run(kCli + " segment --mesh '" + folder_ + "/scene.ply' --prompt '" + out +
                      "/object.prompt.json' --labels '" + out + "/cli.labels.txt'",
                  out + "/cli.log"),
              0)
        << readText(out + "/cli.log");
    EXPECT_EQ(readText(out + "/cli.labels.txt"), readText(out + "/object.labels.txt"));
  }

  static std::string folder_;
  static SyntheticScene* scene_;
};
std::string ViewerApps::folder_;
SyntheticScene* ViewerApps::scene_ = nullptr;

/// vtkInteractorEventRecorder's log format (StreamVersion 1.1): event x y modifiers keycode
/// repeat keysym, positions in VTK's pixel indices (from the bottom-left).
struct EventLog {
  std::ostringstream text;
  EventLog() { text << "# StreamVersion 1.1\n"; }
  void key(char key) {
    const int code = key;
    text << "KeyPressEvent 10 10 0 " << code << " 1 " << key << "\n";
    text << "CharEvent 10 10 0 " << code << " 1 " << key << "\n";
    text << "KeyReleaseEvent 10 10 0 " << code << " 1 " << key << "\n";
  }
  /// b, then a left-button drag from (x0, y0) to (x1, y1) in ten moves.
  void boxDrag(int x0, int y0, int x1, int y1) {
    key('b');
    text << "MouseMoveEvent " << x0 << " " << y0 << " 0 0 0 0\n";
    text << "LeftButtonPressEvent " << x0 << " " << y0 << " 0 0 0 0\n";
    for (int step = 1; step <= 10; ++step) {
      text << "MouseMoveEvent " << x0 + (x1 - x0) * step / 10 << " " << y0 + (y1 - y0) * step / 10
           << " 0 0 0 0\n";
    }
    text << "LeftButtonReleaseEvent " << x1 << " " << y1 << " 0 0 0 0\n";
  }
  /// A left click (press and release without moving) at (x, y).
  void click(int x, int y) {
    text << "MouseMoveEvent " << x << " " << y << " 0 0 0 0\n";
    text << "LeftButtonPressEvent " << x << " " << y << " 0 0 0 0\n";
    text << "LeftButtonReleaseEvent " << x << " " << y << " 0 0 0 0\n";
  }
  void write(const std::string& path) const { writeTextFileAtomically(path, text.str()); }
};

/// The event positions of a drag whose rectangle holds `rect` (rounded outwards).
struct Drag {
  int x0, y0, x1, y1;
  explicit Drag(const BoxPrompt& box) {
    const int height = box.camera.height;
    x0 = static_cast<int>(std::floor(box.rect.u_min));
    x1 = static_cast<int>(std::ceil(box.rect.u_max));
    y0 = height - 1 - static_cast<int>(std::floor(box.rect.v_min));
    y1 = height - 1 - static_cast<int>(std::ceil(box.rect.v_max));
  }
  PixelRect rect(int height) const {
    return {double(x0), double(height - 1 - y0), double(x1), double(height - 1 - y1)};
  }
};

void expectSameRect(const PixelRect& a, const PixelRect& b) {
  EXPECT_EQ(a.u_min, b.u_min);
  EXPECT_EQ(a.v_min, b.v_min);
  EXPECT_EQ(a.u_max, b.u_max);
  EXPECT_EQ(a.v_max, b.v_max);
}

void expectSameCamera(const PinholeCamera& a, const PinholeCamera& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_NEAR(a.fx, b.fx, 1e-9);
  EXPECT_NEAR(a.fy, b.fy, 1e-9);
  EXPECT_NEAR(a.cx, b.cx, 1e-9);
  EXPECT_NEAR(a.cy, b.cy, 1e-9);
  EXPECT_LT((a.world_to_camera - b.world_to_camera).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(ViewerApps, ReplayedRubberBandExtractsTheObjectAndTheSavedPromptReproducesIt) {
  const std::string out = folder_ + "/replay";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  const Drag drag(loose);
  EventLog events;
  events.boxDrag(drag.x0, drag.y0, drag.x1, drag.y1);
  events.key('s');
  events.write(out + "/events.log");

  ASSERT_EQ(replayInViewer(out), 0) << readText(out + "/viewer.log");

  // The saved prompt: the dragged rectangle, seen through the view's camera.
  const std::vector<BoxPrompt> saved = readPrompt(out + "/object.prompt.json");
  ASSERT_EQ(saved.size(), 1u);
  expectSameCamera(saved[0].camera, loose.camera);
  const PixelRect expected = drag.rect(loose.camera.height);
  expectSameRect(saved[0].rect, expected);
  EXPECT_FALSE(saved[0].depth);

  // The saved labels find the object; the mesh holds exactly the object's faces.
  const std::vector<std::uint8_t> labels = readMask(out + "/object.labels.txt");
  const double iou = scoreBinary(labels, truthOf(1)).iou();
  EXPECT_GE(iou, 0.9);
  std::int64_t object_faces = 0;
  for (std::uint8_t label : labels) object_faces += label;
  EXPECT_EQ(static_cast<std::int64_t>(loadMesh(out + "/object.ply").polygons.size()), object_faces);

  // `grabcut3d segment` with the saved prompt gives the very same labels file.
  expectTheCliReproducesTheSavedLabels(out);
  std::cout << "replayed box: IoU " << iou << ", " << object_faces << " object faces\n";
}

TEST_F(ViewerApps, SecondBoxUndoAndDepthRangeKeepTheSavedPromptReproducible) {
  const std::string out = folder_ + "/undo";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  const Drag wide(loose), tight(scene_->objects[0].tight_box);
  EventLog events;
  events.boxDrag(wide.x0, wide.y0, wide.x1, wide.y1);
  events.boxDrag(tight.x0, tight.y0, tight.x1, tight.y1);
  events.key('u');  // back to the wide box alone
  events.key('d');  // depth range on
  events.key('s');
  events.write(out + "/events.log");
  ASSERT_EQ(replayInViewer(out), 0) << readText(out + "/viewer.log");
  const std::string log = readText(out + "/viewer.log");
  EXPECT_NE(log.find("2 boxes |"), std::string::npos) << log;
  EXPECT_NE(log.find("1 box (depth) |"), std::string::npos) << log;

  const std::vector<BoxPrompt> saved = readPrompt(out + "/object.prompt.json");
  ASSERT_EQ(saved.size(), 1u);
  EXPECT_EQ(saved[0].rect.u_max, wide.rect(loose.camera.height).u_max);
  ASSERT_TRUE(saved[0].depth);
  // The depth span of the visible surface under the box, around the object's depth.
  const double object_depth = loose.camera.toCamera(scene_->objects[0].centre).z();
  EXPECT_LT(saved[0].depth->first, object_depth);
  EXPECT_GT(saved[0].depth->second, object_depth);

  const std::vector<std::uint8_t> labels = readMask(out + "/object.labels.txt");
  EXPECT_GE(scoreBinary(labels, truthOf(1)).iou(), 0.9);
  expectTheCliReproducesTheSavedLabels(out);
}

// A box drawn while another box's cut runs cancels that cut and replaces its box: the result,
// and what s saves, are the second box's alone. --hold-cut-at (a switch for tests) pauses each
// cut as its first max-flow starts, until a new cut cancels it or the save waits for it, so the
// second box comes while the first cut runs however fast the machine is.
TEST_F(ViewerApps, BoxDrawnDuringACutReplacesTheBoxBeingCut) {
  const std::string out = folder_ + "/during";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  const Drag second(loose);
  EventLog events;
  events.boxDrag(20, loose.camera.height - 20, 140, loose.camera.height - 140);  // top left
  events.boxDrag(second.x0, second.y0, second.x1, second.y1);
  events.key('s');  // while the second cut is held: saved once it is done
  events.write(out + "/events.log");
  ASSERT_EQ(replayInViewer(out, "--hold-cut-at max_flow"), 0) << readText(out + "/viewer.log");
  const std::string log = readText(out + "/viewer.log");
  EXPECT_NE(log.find("cancelled the running cut"), std::string::npos) << log;
  // One cut finished, the second box's: the first never showed.
  std::size_t finished = 0;
  for (std::size_t at = log.find("| in the box:"); at != std::string::npos;
       at = log.find("| in the box:", at + 1))
    ++finished;
  EXPECT_EQ(finished, 1u) << log;
  EXPECT_NE(log.find("\n1 box |"), std::string::npos) << log;

  const std::vector<BoxPrompt> saved = readPrompt(out + "/object.prompt.json");
  ASSERT_EQ(saved.size(), 1u);
  const PixelRect expected = second.rect(loose.camera.height);
  expectSameRect(saved[0].rect, expected);
  const std::vector<std::uint8_t> labels = readMask(out + "/object.labels.txt");
  EXPECT_GE(scoreBinary(labels, truthOf(1)).iou(), 0.9);
  // The labels are the second box's alone: `grabcut3d segment` with that box gives them.
  expectTheCliReproducesTheSavedLabels(out);
}

TEST_F(ViewerApps, ReplayedClicksCorrectTheBoxAndTheSavedPromptKeepsThem) {
  const std::string out = folder_ + "/clicks";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  const int height = loose.camera.height;
  const Drag drag(loose);
  // A background click near the box's top-left corner, an object click at the object's centre.
  const Eigen::Vector2d centre =
      loose.camera.project(loose.camera.toCamera(scene_->objects[0].centre));
  const int bx = drag.x0 + 3, by = drag.y0 - 3;
  const int ox = static_cast<int>(std::lround(centre.x())),
            oy = height - 1 - static_cast<int>(std::lround(centre.y()));
  EventLog events;
  events.boxDrag(drag.x0, drag.y0, drag.x1, drag.y1);
  events.key('x');
  events.click(bx, by);
  events.key('o');
  events.click(ox, oy);
  events.key('s');
  events.write(out + "/events.log");
  ASSERT_EQ(replayInViewer(out), 0) << readText(out + "/viewer.log");
  const std::string log = readText(out + "/viewer.log");
  // Both clicks' discs lie inside the box region: the cut runs again on the graph built for
  // the box.
  EXPECT_NE(log.find("1 box + 1 click (graph reused) |"), std::string::npos) << log;
  EXPECT_NE(log.find("1 box + 2 clicks (graph reused) |"), std::string::npos) << log;

  const PromptFile saved = readPromptWithClicks(out + "/object.prompt.json");
  ASSERT_EQ(saved.boxes.size(), 1u);
  ASSERT_EQ(saved.clicks.size(), 2u);
  EXPECT_FALSE(saved.clicks[0].object);
  EXPECT_TRUE(saved.clicks[1].object);
  // The pixel centres of the clicked event positions, seen through the view's camera.
  EXPECT_EQ(saved.clicks[0].pixel, Eigen::Vector2d(bx, height - 1 - by));
  EXPECT_EQ(saved.clicks[1].pixel, Eigen::Vector2d(ox, height - 1 - oy));
  expectSameCamera(saved.clicks[1].camera, loose.camera);

  // The CLI with the saved prompt: the same labels, and each clicked face has its label.
  ASSERT_NO_FATAL_FAILURE(expectTheCliReproducesTheSavedLabels(out));
  const std::string cli_log = readText(out + "/cli.log");
  const std::size_t at = cli_log.find("clicked faces: ");
  ASSERT_NE(at, std::string::npos) << cli_log;
  std::istringstream faces(cli_log.substr(at + 15));
  std::int64_t background_face = -1, object_face = -1;
  faces >> background_face >> object_face;
  const std::vector<std::uint8_t> labels = readMask(out + "/object.labels.txt");
  ASSERT_GE(background_face, 0);
  ASSERT_GE(object_face, 0);
  EXPECT_EQ(labels[background_face], 0);
  EXPECT_EQ(labels[object_face], 1);
  EXPECT_EQ(scene_->face_labels[object_face], 1);  // the click did land on the object
  EXPECT_GE(scoreBinary(labels, truthOf(1)).iou(), 0.9);
}

/// A PNG's pixels, addressed by library pixel (u right, v down).
struct Image {
  vtkNew<vtkPNGReader> reader;
  int width = 0, height = 0;
  explicit Image(const std::string& path) {
    reader->SetFileName(path.c_str());
    reader->Update();
    const int* dims = reader->GetOutput()->GetDimensions();
    width = dims[0];
    height = dims[1];
  }
  Rgb at(int u, int v) const {  // vtkImageData counts rows from the bottom
    auto* pixel =
        static_cast<unsigned char*>(reader->GetOutput()->GetScalarPointer(u, height - 1 - v, 0));
    return {pixel[0], pixel[1], pixel[2]};
  }
};

/// The lit kObjectColour (orange): red dominates, blue is nearly absent. The dimmed grey, the
/// background and the box colours (cyan, magenta, green, yellow) all fail it.
bool objectColoured(const Rgb& c) {
  return c[0] > 60 && c[0] > 1.8 * c[1] && c[0] > 3.0 * c[2];
}
bool boxColoured(const Rgb& c) {
  return c[0] < 90 && c[1] > 140 && c[2] > 160;
}  // cyan

/// Checks an image rendered through `box`'s camera with `labels`: the pixel of every object
/// face centroid not hidden behind a face of the rest is object-coloured, nothing
/// object-coloured lies outside the rectangle (plus a few pixels), and the rectangle's border
/// is drawn in the first box colour.
void checkRender(const std::string& path, const BoxPrompt& box, const SyntheticScene& scene,
                 const std::vector<std::uint8_t>& labels) {
  const Image image(path);
  ASSERT_EQ(image.width, box.camera.width);
  ASSERT_EQ(image.height, box.camera.height);
  const MeshArrays& mesh = scene.mesh;
  vtkSmartPointer<vtkPolyData> polydata = polyDataFromPolygonMesh(polygonMeshFromArrays(mesh));
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(polydata);
  locator->BuildLocator();
  const Eigen::Vector3d eye = box.camera.centre();
  int hits = 0, total = 0, hidden = 0;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    if (!labels[f]) continue;
    const Eigen::Vector3d centroid = faceCentroid(mesh, f);
    // The first face on the line of sight: another object face (the object's front) still
    // shows orange; a face of the rest (an object in front) hides it.
    double start[3] = {eye.x(), eye.y(), eye.z()},
           end[3] = {centroid.x(), centroid.y(), centroid.z()};
    double t = 0.0, x[3], pcoords[3];
    int sub_id = 0;
    vtkIdType cell = -1;
    if (locator->IntersectWithLine(start, end, 1e-9, t, x, pcoords, sub_id, cell) && cell >= 0 &&
        cell != f && !labels[cell]) {
      ++hidden;
      continue;
    }
    const Eigen::Vector2d pixel = box.camera.project(box.camera.toCamera(centroid));
    ++total;
    hits += objectColoured(image.at(int(std::lround(pixel.x())), int(std::lround(pixel.y()))));
  }
  ASSERT_GT(total, 100);
  EXPECT_GE(hits, 0.95 * total) << hits << " of " << total << " visible object faces look orange ("
                                << hidden << " hidden)";
  std::cout << path << ": " << hits << " of " << total << " visible object faces orange, " << hidden
            << " hidden\n";

  constexpr int kMargin = 6;
  int outside = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const bool inside = u >= box.rect.u_min - kMargin && u <= box.rect.u_max + kMargin &&
                          v >= box.rect.v_min - kMargin && v <= box.rect.v_max + kMargin;
      if (!inside) outside += objectColoured(image.at(u, v));
    }
  }
  EXPECT_EQ(outside, 0) << "object-coloured pixels outside the box";

  // The outline: every border pixel of the rectangle is box-coloured within one pixel.
  int border = 0, drawn = 0;
  auto near_box_colour = [&](int u, int v) {
    for (int du = -1; du <= 1; ++du)
      for (int dv = -1; dv <= 1; ++dv)
        if (boxColoured(image.at(u + du, v + dv))) return true;
    return false;
  };
  const int u0 = int(std::lround(box.rect.u_min)), u1 = int(std::lround(box.rect.u_max));
  const int v0 = int(std::lround(box.rect.v_min)), v1 = int(std::lround(box.rect.v_max));
  for (int u = u0 + 2; u <= u1 - 2; ++u) {
    border += 2;
    drawn += near_box_colour(u, v0) + near_box_colour(u, v1);
  }
  for (int v = v0 + 2; v <= v1 - 2; ++v) {
    border += 2;
    drawn += near_box_colour(u0, v) + near_box_colour(u1, v);
  }
  EXPECT_GE(drawn, 0.97 * border) << drawn << " of " << border << " border pixels drawn";
}

TEST_F(ViewerApps, ScreenshotAndRenderShowTheObjectWhereItProjectsAndTheBoxOutline) {
  const std::string out = folder_ + "/shots";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const std::string scene = "'" + folder_ + "/scene.ply'";
  const std::string prompt = "'" + folder_ + "/object_1.prompt.json'";
  ASSERT_EQ(run(kCli + " segment --mesh " + scene + " --prompt " + prompt + " --labels '" + out +
                    "/labels.txt'",
                out + "/segment.log"),
            0);
  const std::vector<std::uint8_t> labels = readMask(out + "/labels.txt");
  const BoxPrompt& box = scene_->objects[0].loose_box;

  ASSERT_EQ(run(kViewer + " " + scene + " --prompt " + prompt + " --screenshot '" + out +
                    "/viewer.png' --exit",
                out + "/viewer.log"),
            0)
      << readText(out + "/viewer.log");
  checkRender(out + "/viewer.png", box, *scene_, labels);

  ASSERT_EQ(run(kCli + " render --mesh " + scene + " --labels '" + out + "/labels.txt' --prompt " +
                    prompt + " --png '" + out + "/render.png'",
                out + "/render.log"),
            0)
      << readText(out + "/render.log");
  checkRender(out + "/render.png", box, *scene_, labels);

  // The whole scene from the front: the object is there, in a 1024 x 768 image.
  ASSERT_EQ(run(kCli + " render --mesh " + scene + " --labels '" + out + "/labels.txt' --prompt " +
                    prompt + " --camera fit --png '" + out + "/fit.png'",
                out + "/fit.log"),
            0)
      << readText(out + "/fit.log");
  const Image fit(out + "/fit.png");
  ASSERT_EQ(fit.width, 1024);
  ASSERT_EQ(fit.height, 768);
  int orange = 0;
  for (int v = 0; v < fit.height; ++v)
    for (int u = 0; u < fit.width; ++u) orange += objectColoured(fit.at(u, v));
  EXPECT_GT(orange, 500);
}

TEST_F(ViewerApps, VertexColoursShowInRendersAndTheRestIsDimmed) {
  const std::string out = folder_ + "/colours";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  // A flat 20 x 20 grid in z = 0, every vertex green (ASCII PLY with red, green, blue).
  constexpr int kCells = 20;
  std::ostringstream ply;
  ply << "ply\nformat ascii 1.0\nelement vertex " << (kCells + 1) * (kCells + 1)
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      << "property uchar green\nproperty uchar blue\nelement face " << 2 * kCells * kCells
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int y = 0; y <= kCells; ++y)
    for (int x = 0; x <= kCells; ++x) ply << x << " " << y << " 0 40 200 60\n";
  for (int y = 0; y < kCells; ++y) {
    for (int x = 0; x < kCells; ++x) {
      const int a = y * (kCells + 1) + x, b = a + 1, c = a + kCells + 1, d = c + 1;
      ply << "3 " << a << " " << b << " " << d << "\n3 " << a << " " << d << " " << c << "\n";
    }
  }
  writeTextFileAtomically(out + "/grid.ply", ply.str());
  std::string zeros, ones;
  for (int f = 0; f < 2 * kCells * kCells; ++f) {
    zeros += "0\n";
    ones += "1\n";
  }
  writeTextFileAtomically(out + "/rest.txt", zeros);
  writeTextFileAtomically(out + "/object.txt", ones);

  auto centre_pixel = [&](const std::string& labels, const std::string& name) {
    const std::string png = out + "/" + name + ".png";
    EXPECT_EQ(run(kCli + " render --mesh '" + out + "/grid.ply' " + labels + " --png '" + png + "'",
                  out + "/" + name + ".log"),
              0)
        << readText(out + "/" + name + ".log");
    const Image image(png);
    return image.at(image.width / 2, image.height / 2);
  };
  const Rgb own = centre_pixel("", "own");
  EXPECT_GT(own[1], 60);
  EXPECT_GT(own[1], 2 * own[0]);
  EXPECT_GT(own[1], 2 * own[2]);
  const Rgb rest = centre_pixel("--labels '" + out + "/rest.txt'", "rest");
  EXPECT_GT(rest[1], 2 * rest[0]) << "still green";
  EXPECT_NEAR(rest[1], kDimFactor * own[1], 0.1 * own[1]) << "dimmed";
  EXPECT_TRUE(objectColoured(centre_pixel("--labels '" + out + "/object.txt'", "object")));
}

TEST_F(ViewerApps, BadInputExitsWithStatusTwoNamingTheProblemAndWritesNothing) {
  const std::string out = folder_ + "/bad";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const std::string scene = "'" + folder_ + "/scene.ply'";
  const std::string png = "'" + out + "/never.png'";
  writeTextFileAtomically(out + "/short.txt", "1\n0\n1\n");
  struct Case {
    std::string command, phrase;
  };
  const std::vector<Case> cases = {
      {kCli + " render --mesh " + scene + " --labels '" + out + "/missing.txt' --png " + png,
       "missing.txt"},
      {kCli + " render --mesh " + scene + " --labels '" + out + "/short.txt' --png " + png,
       "short.txt"},
      {kCli + " render --mesh " + scene + " --camera from-prompt --png " + png, "needs --prompt"},
      {kCli + " render --mesh '" + out + "/none.ply' --png " + png, "none.ply"},
      {"env -u DISPLAY " + kCli + " render --mesh " + scene + " --png " + png, "xvfb-run"},
      {kViewer + " '" + out + "/none.ply' --screenshot " + png + " --exit", "none.ply"},
      {kViewer + " " + scene + " --replay '" + out + "/none.log' --exit", "none.log"},
      {"env -u DISPLAY " + kViewer + " " + scene + " --screenshot " + png + " --exit", "xvfb-run"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(run(c.command, out + "/err.log"), 2) << c.command;
    EXPECT_NE(readText(out + "/err.log").find(c.phrase), std::string::npos)
        << c.command << ": " << readText(out + "/err.log");
  }
  EXPECT_FALSE(exists(out + "/never.png"));
}

/// The 0/1 labels of a labels file with one line per pixel; `object`: the truth file's id
/// that counts as 1 (the rest 0).
std::vector<std::uint8_t> readPixelLabels(const std::string& path, int object = 1) {
  std::ifstream in(path);
  std::vector<std::uint8_t> labels;
  for (int label = 0; in >> label;) labels.push_back(label == object);
  return labels;
}

/// grabcut3d_viewer --capture on a generated recording (`grabcut3d generate --frames 12 --oni`,
/// the camera turning about object 1, per-pixel truth per frame): a replayed drag around the
/// object on frame 0, eight ticks of the play clock, s. A replay lets each frame be read and
/// followed before the next event, and each TimerEvent of the log advances one frame, so the
/// saved frame is frame 8 on any machine.
TEST_F(ViewerApps, CaptureReplayFollowsTheObjectAndSavesTheFrame) {
  const std::string out = folder_ + "/capture";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  ASSERT_EQ(run(kCli + " generate --out '" + out + "/rec' --faces 40000 --objects 3 --seed 2 " +
                    "--frames 12 --oni",
                out + "/generate.log"),
            0)
      << readText(out + "/generate.log");
  const std::string frames = out + "/rec/frames";
  std::istringstream rect_text(readText(frames + "/rect.txt"));
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  char comma = 0;
  rect_text >> u0 >> comma >> v0 >> comma >> u1 >> comma >> v1;
  ASSERT_GT(u1, u0);
  constexpr int kHeight = 480;  // the generated frames are 640 x 480: the window's size
  EventLog events;
  events.boxDrag(u0, kHeight - 1 - v0, u1, kHeight - 1 - v1);
  for (int tick = 0; tick < 8; ++tick) events.text << "TimerEvent 10 10 0 0 0 0\n";
  events.key('s');
  events.write(out + "/events.log");
  const std::string saved = out + "/saved";
  ASSERT_EQ(run(kViewer + " --capture '" + frames + "/capture.oni' --replay '" + out +
                    "/events.log' --out '" + saved + "' --screenshot '" + out + "/shot.png' --exit",
                out + "/viewer.log"),
            0)
      << readText(out + "/viewer.log");
  const std::string log = readText(out + "/viewer.log");
  EXPECT_NE(log.find("box [" + std::to_string(u0) + ".0, " + std::to_string(v0) + ".0, " +
                     std::to_string(u1) + ".0, " + std::to_string(v1) + ".0] on frame 0"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("frame 0: object "), std::string::npos) << log;

  // One frame saved, a followed one: frame 8, with capture's files and report.
  int saved_frame = -1;
  for (int n = 0; n < 12; ++n)
    if (exists(saved + "/frame_" + std::to_string(n) + ".report.json")) {
      EXPECT_EQ(saved_frame, -1) << "two frames saved";
      saved_frame = n;
    }
  ASSERT_EQ(saved_frame, 8) << log;
  const std::string stem = saved + "/frame_8";
  for (const char* suffix : {".object.ply", ".object.pcd", ".labels.txt", ".png"})
    EXPECT_TRUE(exists(stem + suffix)) << stem << suffix;
  const std::vector<std::uint8_t> labels = readPixelLabels(stem + ".labels.txt");
  const std::vector<std::uint8_t> truth = readPixelLabels(frames + "/frame_008.truth.txt");
  ASSERT_EQ(labels.size(), 640u * 480u);
  ASSERT_EQ(truth.size(), labels.size());
  const double iou = scoreBinary(labels, truth).iou();
  EXPECT_GT(iou, 0.9);
  std::int64_t object_pixels = 0;
  for (std::uint8_t label : labels) object_pixels += label;
  const std::string report = readText(stem + ".report.json");
  EXPECT_NE(report.find("\"object_points\": " + std::to_string(object_pixels)), std::string::npos)
      << report;
  EXPECT_NE(report.find("\"frame\": 8"), std::string::npos) << report;
  // The object's faces: a PLY with faces.
  EXPECT_GT(loadMesh(stem + ".object.ply").polygons.size(), 100u);

  // The window shows frame 8 as the saved picture shows it (but for the text lines).
  const Image shot(out + "/shot.png"), picture(stem + ".png");
  ASSERT_EQ(shot.width, 640);
  ASSERT_EQ(shot.height, 480);
  ASSERT_EQ(picture.width, 640);
  int same = 0, compared = 0;
  for (int v = 40; v < shot.height - 60; ++v)
    for (int u = 0; u < shot.width; ++u) {
      const Rgb a = shot.at(u, v), b = picture.at(u, v);
      ++compared;
      same +=
          std::abs(a[0] - b[0]) <= 2 && std::abs(a[1] - b[1]) <= 2 && std::abs(a[2] - b[2]) <= 2;
    }
  EXPECT_GE(same, 0.99 * compared) << same << " of " << compared << " pixels as saved";
  std::cout << "capture replay: frame " << saved_frame << " saved, IoU " << iou << ", "
            << object_pixels << " object pixels\n";

  // --paused: the ticks advance nothing; n steps one frame each (and the box is followed).
  EventLog paused;
  paused.boxDrag(u0, kHeight - 1 - v0, u1, kHeight - 1 - v1);
  for (int tick = 0; tick < 5; ++tick) paused.text << "TimerEvent 10 10 0 0 0 0\n";
  paused.key('n');
  paused.key('n');
  paused.key('s');
  paused.write(out + "/paused.log");
  const std::string stepped = out + "/stepped";
  ASSERT_EQ(run(kViewer + " --capture '" + frames + "/capture.oni' --paused --replay '" + out +
                    "/paused.log' --out '" + stepped + "' --exit",
                out + "/paused.txt"),
            0)
      << readText(out + "/paused.txt");
  EXPECT_TRUE(exists(stepped + "/frame_2.report.json")) << readText(out + "/paused.txt");
  EXPECT_FALSE(exists(stepped + "/frame_3.report.json"));
  EXPECT_GT(scoreBinary(readPixelLabels(stepped + "/frame_2.labels.txt"),
                        readPixelLabels(frames + "/frame_002.truth.txt"))
                .iou(),
            0.9);
}

/// The object orange blended over any grey (the picture's 2 / 3 orange): red well above green,
/// green above blue.
bool blendedOrange(const Rgb& c) {
  return c[0] > c[1] + 60 && c[1] > c[2] + 20;
}

/// A depth-only recording (no colour stream) is shown shaded by depth: grey pixels, nearer
/// brighter, and the object in the box orange.
TEST_F(ViewerApps, CaptureDepthOnlyRecordingIsShadedByDepth) {
  const std::string out = folder_ + "/depth_only";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  std::vector<DepthColourFrame> recording(2);
  for (int k = 0; k < 2; ++k) {
    const SyntheticFrame frame = renderSyntheticFrame(*scene_, loose.camera, 1.0, 7 + k);
    recording[k].width = loose.camera.width;
    recording[k].height = loose.camera.height;
    recording[k].depth_mm = frame.depth_mm;  // and no rgb
  }
  writeOniRecording(out + "/depth.oni", recording, loose.camera);
  const PixelRect& r = loose.rect;
  std::ostringstream rect;
  rect << int(std::floor(r.u_min)) << "," << int(std::floor(r.v_min)) << ","
       << int(std::ceil(r.u_max)) << "," << int(std::ceil(r.v_max));
  ASSERT_EQ(run(kViewer + " --capture '" + out + "/depth.oni' --rect " + rect.str() +
                    " --screenshot '" + out + "/shot.png' --exit",
                out + "/viewer.log"),
            0)
      << readText(out + "/viewer.log");
  EXPECT_NE(readText(out + "/viewer.log").find("shaded by depth"), std::string::npos);
  const Image shot(out + "/shot.png");
  ASSERT_EQ(shot.width, loose.camera.width);
  int grey = 0, orange = 0, coloured = 0, brightest = 0, darkest = 255;
  // Below the help line and above the status lines.
  for (int v = 40; v < shot.height - 60; ++v)
    for (int u = 0; u < shot.width; ++u) {
      const Rgb c = shot.at(u, v);
      const bool in_box =
          u >= r.u_min - 3 && u <= r.u_max + 3 && v >= r.v_min - 3 && v <= r.v_max + 3;
      if (blendedOrange(c)) {
        orange += 1;
      } else if (!in_box && c[0] == c[1] && c[1] == c[2]) {
        grey += 1;
        brightest = std::max<int>(brightest, c[0]);
        darkest = std::min<int>(darkest, c[0]);
      } else if (!in_box) {
        coloured += 1;
      }
    }
  EXPECT_EQ(coloured, 0) << "pixels outside the box that are not grey";
  EXPECT_GT(grey, 10000);
  EXPECT_GT(brightest - darkest, 100) << "shaded by depth: " << darkest << " to " << brightest;
  EXPECT_GT(orange, 1000) << "the object in the box";
}

TEST_F(ViewerApps, CaptureBadInputExitsWithStatusTwoNamingItAndWritesNothing) {
  const std::string out = folder_ + "/capture_bad";
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  // A short recording, and a file that only looks like one.
  const BoxPrompt& loose = scene_->objects[0].loose_box;
  const SyntheticFrame frame = renderSyntheticFrame(*scene_, loose.camera, 1.0, 3);
  DepthColourFrame recorded;
  recorded.width = loose.camera.width;
  recorded.height = loose.camera.height;
  recorded.depth_mm = frame.depth_mm;
  writeOniRecording(out + "/one.oni", {recorded}, loose.camera);
  writeTextFileAtomically(out + "/junk.oni", "not a recording\n");
  const std::string never = " --out '" + out + "/never' --exit";
  const std::string one = kViewer + " --capture '" + out + "/one.oni'";
  struct Case {
    std::string command, phrase;
  };
  const std::vector<Case> cases = {
      {kViewer + " --capture '" + out + "/none.oni'" + never, "none.oni"},
      {kViewer + " --capture '" + folder_ + "/scene.ply'" + never, "scene.ply: not a capture"},
      {kViewer + " --capture '" + out + "/junk.oni'" + never, "junk.oni"},
      {one + " --rect 700,500,800,600" + never, "[700.0, 500.0, 800.0, 600.0] does not fit"},
      {one + " --rect 1,2,3" + never, "--rect 1,2,3"},
      {one + " '" + folder_ + "/scene.ply'" + never, "takes no SCENE"},
      {kViewer + " '" + folder_ + "/scene.ply' --rect 1,2,3,4" + never, "need --capture"},
      {one + " --replay '" + out + "/none.log'" + never, "none.log"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(run(c.command, out + "/err.log"), 2) << c.command;
    EXPECT_NE(readText(out + "/err.log").find(c.phrase), std::string::npos)
        << c.command << ": " << readText(out + "/err.log");
  }
  EXPECT_FALSE(exists(out + "/never"));
}

}  // namespace
}  // namespace grabcut3d
