// A test fixture holding the Cornell box as a core Scene on an Embree device
// of its own: what the core render tests (border, progress) render.
#pragma once
#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "io/gltf_loader.h"
#include "scene/scene.h"

namespace lantern {

struct CornellFixture : ::testing::Test {
  RTCDevice device = rtcNewDevice("verbose=0");
  std::shared_ptr<const Scene> scene;
  void SetUp() override {
    SceneDesc d;
    load_gltf(std::string(LANTERN_SCENES_DIR) + "/cornell-box.gltf", GltfLoadOptions{}, Warnings{}, d);
    scene = std::make_shared<Scene>(device, d, Warnings{});
  }
  void TearDown() override {
    scene.reset();
    rtcReleaseDevice(device);
  }
};

}  // namespace lantern
