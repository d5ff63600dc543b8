#include "SundialsHandles.hpp"

#include "shearjam/core/Errors.hpp"

namespace shearjam::integrate::detail {

ContextHandle::ContextHandle() {
  if (SUNContext_Create(nullptr, &context_) != 0 || !context_)
    throw NumericalError("SUNContext_Create failed");
}

ContextHandle::~ContextHandle() { SUNContext_Free(&context_); }

}  // namespace shearjam::integrate::detail
