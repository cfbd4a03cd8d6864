// offboard/render/scene_renderer.cpp — mjv/mjr into an offscreen buffer.
#include "offboard/render/scene_renderer.h"

#include <algorithm>
#include <cstring>

#include "offboard/model/mujoco_errors.h"

namespace hrp2::render {
namespace {

struct MakeArgs {
  mjModel* m;
  mjvScene* scene;
  mjrContext* context;
};
void makeContexts(void* p) {
  auto* a = static_cast<MakeArgs*>(p);
  mjv_makeScene(a->m, a->scene, 4000);
  mjr_makeContext(a->m, a->context, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, a->context);
}

}  // namespace

Expected<std::unique_ptr<SceneRenderer>> SceneRenderer::create(mjModel* m, int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return makeError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (16..8192)");
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, height);
  std::unique_ptr<SceneRenderer> r(new SceneRenderer(m, width, height));
  mjv_defaultScene(&r->scene_);
  mjv_defaultOption(&r->option_);
  mjr_defaultContext(&r->context_);
  MakeArgs args{m, &r->scene_, &r->context_};
  char err[512];
  if (!model::guarded(makeContexts, &args, err, sizeof err)) return makeError(std::string("MuJoCo rendering: ") + err);
  r->made_ = true;
  if (r->context_.currentBuffer != mjFB_OFFSCREEN) return makeError("MuJoCo rendering: no offscreen framebuffer in this GL context");
  const mjrRect full = mjr_maxViewport(&r->context_);
  if (full.width < width || full.height < height)
    return makeError("MuJoCo rendering: the offscreen buffer is " + std::to_string(full.width) + "x" + std::to_string(full.height) +
                     ", smaller than the image");
  return r;
}

SceneRenderer::~SceneRenderer() {
  if (made_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
}

Status SceneRenderer::render(mjData* d, const mjvCamera& cam, const std::string& overlay, std::vector<unsigned char>& rgb) {
  const mjrRect viewport{0, 0, width_, height_};
  mjvCamera c = cam;
  mjv_updateScene(m_, d, &option_, nullptr, &c, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  if (!overlay.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.c_str(), nullptr, &context_);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  flipped_.resize(row * static_cast<std::size_t>(height_));
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  if (const int e = mjr_getError(); e != 0) return makeError("OpenGL error " + std::to_string(e) + " while rendering");
  rgb.resize(flipped_.size());
  for (int y = 0; y < height_; ++y)  // GL's first row is the bottom one
    std::memcpy(rgb.data() + row * static_cast<std::size_t>(y), flipped_.data() + row * static_cast<std::size_t>(height_ - 1 - y), row);
  return Status::Ok();
}

}  // namespace hrp2::render
