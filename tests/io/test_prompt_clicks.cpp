// The prompt file's clicks: they parse, round-trip, and fail with messages naming the element.

#include <gtest/gtest.h>

#include <string>
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/prompt_io.h"

namespace grabcut3d {
namespace {

using namespace testing;

TEST(ClickPrompt, PromptFileClicksRoundTripAndFailByElement) {
  const std::string camera = R"({"width":640,"height":480,"fx":525,"fy":525,"cx":319.5,"cy":239.5,)"
                             R"("world_to_camera":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})";
  const std::string boxes = R"({"boxes":[{"camera":)" + camera + R"(,"rect":[10,10,100,100]}])";
  const std::string ok = boxes + R"(,"clicks":[{"camera":)" + camera +
                         R"(,"pixel":[20,30],"object":true},{"camera":)" + camera +
                         R"(,"pixel":[40.5,50],"object":false}]})";
  const PromptFile prompt = parsePromptWithClicks(ok, "p.json");
  ASSERT_EQ(prompt.clicks.size(), 2u);
  EXPECT_EQ(prompt.clicks[0].pixel, Eigen::Vector2d(20, 30));
  EXPECT_TRUE(prompt.clicks[0].object);
  EXPECT_FALSE(prompt.clicks[1].object);
  EXPECT_EQ(parsePrompt(ok, "p.json").size(), 1u);
  const PromptFile again =
      parsePromptWithClicks(promptToJson(prompt.boxes, prompt.clicks), "again");
  ASSERT_EQ(again.clicks.size(), 2u);
  EXPECT_EQ(again.clicks[1].pixel, prompt.clicks[1].pixel);
  EXPECT_EQ(again.clicks[1].object, false);
  EXPECT_EQ(again.clicks[1].camera.world_to_camera, prompt.clicks[1].camera.world_to_camera);
  EXPECT_TRUE(parsePromptWithClicks(boxes + "}", "p.json").clicks.empty());
  EXPECT_EQ(promptToJson(prompt.boxes).find("clicks"), std::string::npos);

  const auto expectError = [&](const std::string& clicks, const std::string& phrase) {
    try {
      parsePromptWithClicks(boxes + R"(,"clicks":)" + clicks + "}", "p.json");
      ADD_FAILURE() << "accepted " << clicks;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(phrase), std::string::npos)
          << error.what() << " (wanted: " << phrase << ")";
    }
  };
  const std::string good = R"({"camera":)" + camera + R"(,"pixel":[20,30],"object":true})";
  expectError("{}", "p.json: clicks: expected an array of clicks");
  expectError(
      "[" + good + "," + good + R"(,{"camera":)" + camera + R"(,"pixel":[1],"object":true}])",
      "p.json: clicks[2].pixel: expected an array of 2 numbers");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,"a"],"object":true}])",
              "clicks[0].pixel[1]: expected a number");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,2]}])",
              "clicks[0]: missing field \"object\"");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,2],"object":1}])",
              "clicks[0].object: expected true (object) or false (background)");
  expectError(R"([{"pixel":[1,2],"object":true}])", "clicks[0]: missing field \"camera\"");
  expectError(R"([{"camera":{"width":640},"pixel":[1,2],"object":true}])",
              "clicks[0].camera: missing field \"height\"");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[700,2],"object":true}])",
              "p.json: click 0: pixel (700.000000, 2.000000) lies outside the 640 x 480 image");
  expectError("[3]", "clicks[0]: expected an object");
}
}  // namespace
}  // namespace grabcut3d
