#include "engine/core/SunContext.hpp"

#include <stdexcept>
#include <utility>

namespace rotorsweep {

SunContext::SunContext() {
  if (SUNContext_Create(nullptr, &ctx_) != 0 || ctx_ == nullptr) {
    ctx_ = nullptr;
    throw std::runtime_error("SUNContext_Create failed");
  }
}

SunContext::~SunContext() { reset(); }

SunContext::SunContext(SunContext&& other) noexcept : ctx_(std::exchange(other.ctx_, nullptr)) {}

SunContext& SunContext::operator=(SunContext&& other) noexcept {
  if (this != &other) {
    reset();
    ctx_ = std::exchange(other.ctx_, nullptr);
  }
  return *this;
}

void SunContext::reset() noexcept {
  if (ctx_ != nullptr) {
    SUNContext_Free(&ctx_);
    ctx_ = nullptr;
  }
}

}  // namespace rotorsweep
