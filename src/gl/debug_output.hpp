#pragma once
// Routes KHR_debug messages (core since OpenGL 4.3) to the log: errors as errors, performance
// and portability notes as warnings, the rest at debug level.

namespace littoral::gl {

void install_debug_output();

}  // namespace littoral::gl
