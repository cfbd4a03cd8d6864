// offboard/render/gl_context.cpp — the GLFW invisible window.
#include "offboard/render/gl_context.h"

#include <cstdlib>
#include <string>

#include <GLFW/glfw3.h>

namespace hrp2::render {
namespace {

std::string g_glfw_error;  // the latest message of GLFW's error callback
void onGlfwError(int code, const char* description) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description != nullptr ? description : "");
}

}  // namespace

Expected<std::unique_ptr<GlContext>> GlContext::create() {
  glfwSetErrorCallback(onGlfwError);
  const char* display = std::getenv("DISPLAY");
  const std::string hint = (display == nullptr || *display == '\0')
                               ? " (DISPLAY is not set: run under xvfb-run -a, e.g. tests/pictures/render.sh)"
                               : std::string(" (DISPLAY=") + display + ")";
  if (glfwInit() != GLFW_TRUE) return makeError("cannot initialise GLFW: " + g_glfw_error + hint);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(64, 64, "hrp2-render", nullptr, nullptr);
  if (w == nullptr) {
    glfwTerminate();
    return makeError("cannot create a GL context: " + g_glfw_error + hint);
  }
  glfwMakeContextCurrent(w);
  return std::unique_ptr<GlContext>(new GlContext(w));
}

GlContext::~GlContext() {
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace hrp2::render
