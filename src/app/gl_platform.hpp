#pragma once
// The GL context a command asked for with --platform.

#include "app/commands.hpp"
#include "gl/context.hpp"

#include <memory>

namespace littoral::app {

std::unique_ptr<gl::Context> make_context(Platform platform);

}  // namespace littoral::app
