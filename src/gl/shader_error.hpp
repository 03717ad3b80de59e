#pragma once
// The error of a shader that cannot be read, assembled, compiled or linked; its message names
// the file and line (gl/detail/shader_log.hpp).

#include "core/error.hpp"

namespace littoral::gl {

class ShaderError : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

}  // namespace littoral::gl
