#include "renderers/osmesa/offscreen_gl_context.hpp"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace vireloc::render {

struct OffscreenGlContext::Impl {
  OSMesaContext context = nullptr;
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> buffer;  // the default framebuffer's pixels (OSMesa owns none)

  ~Impl() {
    if (context == nullptr) return;
    if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
  }
};

Result<OffscreenGlContext> OffscreenGlContext::Create(int width_px, int height_px,
                                                      int depth_bits) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            depth_bits,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  auto impl = std::make_unique<Impl>();
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl->context == nullptr) {
    return Status::Error(
        "OSMesaCreateContextAttribs: could not create a GL 3.3 core profile context");
  }
  impl->width_px = width_px;
  impl->height_px = height_px;
  impl->buffer.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  OffscreenGlContext result(std::move(impl));
  if (!result.MakeCurrent()) {
    return Status::Error("OSMesaMakeCurrent failed for a " + std::to_string(width_px) + "x" +
                         std::to_string(height_px) + " buffer");
  }
  return result;
}

OffscreenGlContext::OffscreenGlContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenGlContext::OffscreenGlContext(OffscreenGlContext&&) noexcept = default;
OffscreenGlContext& OffscreenGlContext::operator=(OffscreenGlContext&&) noexcept = default;
OffscreenGlContext::~OffscreenGlContext() = default;

bool OffscreenGlContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == impl_->context) return true;
  return OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE,
                           impl_->width_px, impl_->height_px) == GL_TRUE;
}

std::string OffscreenGlContext::Description() {
  if (!MakeCurrent()) return "(no current context)";
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

}  // namespace vireloc::render
