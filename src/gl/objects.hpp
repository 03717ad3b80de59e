#pragma once
// One move-only RAII type per OpenGL object kind. A default-constructed object is empty, needs
// no context and destroys nothing; create() makes a new GL object (a context must be current);
// adopt() takes ownership of a raw name and release() gives it up. Copies are impossible.

#include <epoxy/gl.h>

#include <cstddef>
#include <utility>

namespace littoral::gl {

template <typename Kind>
class Object {
 public:
  Object() noexcept = default;
  ~Object() { reset(); }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  Object(Object&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }

  template <typename... Args>
  static Object create(Args... args) {
    return adopt(Kind::create(args...));
  }
  static Object adopt(GLuint name) noexcept {
    Object object;
    object.name_ = name;
    return object;
  }
  GLuint release() noexcept { return std::exchange(name_, 0); }
  void reset() noexcept {
    if (name_ != 0) Kind::destroy(name_);
    name_ = 0;
  }

  GLuint name() const noexcept { return name_; }
  explicit operator bool() const noexcept { return name_ != 0; }

 private:
  GLuint name_ = 0;
};

namespace kinds {

struct Buffer {
  static GLuint create() { GLuint name = 0; glCreateBuffers(1, &name); return name; }
  static void destroy(GLuint name) { glDeleteBuffers(1, &name); }
};
struct Texture {
  static GLuint create(GLenum target) { GLuint name = 0; glCreateTextures(target, 1, &name); return name; }
  static void destroy(GLuint name) { glDeleteTextures(1, &name); }
};
struct Framebuffer {
  static GLuint create() { GLuint name = 0; glCreateFramebuffers(1, &name); return name; }
  static void destroy(GLuint name) { glDeleteFramebuffers(1, &name); }
};
struct Renderbuffer {
  static GLuint create() { GLuint name = 0; glCreateRenderbuffers(1, &name); return name; }
  static void destroy(GLuint name) { glDeleteRenderbuffers(1, &name); }
};
struct VertexArray {
  static GLuint create() { GLuint name = 0; glCreateVertexArrays(1, &name); return name; }
  static void destroy(GLuint name) { glDeleteVertexArrays(1, &name); }
};
struct Query {
  static GLuint create(GLenum target) { GLuint name = 0; glCreateQueries(target, 1, &name); return name; }
  static void destroy(GLuint name) { glDeleteQueries(1, &name); }
};
struct Shader {
  static GLuint create(GLenum stage) { return glCreateShader(stage); }
  static void destroy(GLuint name) { glDeleteShader(name); }
};
struct Program {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint name) { glDeleteProgram(name); }
};

}  // namespace kinds

using Buffer = Object<kinds::Buffer>;
using Texture = Object<kinds::Texture>;
using Framebuffer = Object<kinds::Framebuffer>;
using Renderbuffer = Object<kinds::Renderbuffer>;
using VertexArray = Object<kinds::VertexArray>;
using Query = Object<kinds::Query>;
using Shader = Object<kinds::Shader>;
using Program = Object<kinds::Program>;

// Fence sync objects are pointers, not names, so they get their own type with the same rules.
class Sync {
 public:
  Sync() noexcept = default;
  ~Sync() { reset(); }
  Sync(const Sync&) = delete;
  Sync& operator=(const Sync&) = delete;
  Sync(Sync&& other) noexcept : sync_(std::exchange(other.sync_, nullptr)) {}
  Sync& operator=(Sync&& other) noexcept {
    if (this != &other) {
      reset();
      sync_ = std::exchange(other.sync_, nullptr);
    }
    return *this;
  }

  static Sync fence() { return adopt(glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0)); }
  static Sync adopt(GLsync sync) noexcept {
    Sync object;
    object.sync_ = sync;
    return object;
  }
  GLsync release() noexcept { return std::exchange(sync_, nullptr); }
  void reset() noexcept {
    if (sync_ != nullptr) glDeleteSync(sync_);
    sync_ = nullptr;
  }
  GLsync get() const noexcept { return sync_; }
  explicit operator bool() const noexcept { return sync_ != nullptr; }

 private:
  GLsync sync_ = nullptr;
};

// A vertex buffer for data re-sent every frame (boats' facets, puffs): uploads into the buffer it
// has, re-created larger (and bound as `vertex_array`'s binding 0 with `stride`) when the data
// outgrows it.
class StreamedVertexBuffer {
 public:
  void upload(GLuint vertex_array, GLsizei stride, const void* data, std::size_t bytes) {
    if (bytes > capacity_) {
      buffer_ = Buffer::create();
      glNamedBufferStorage(buffer_.name(), static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
      capacity_ = bytes;
      glVertexArrayVertexBuffer(vertex_array, 0, buffer_.name(), 0, stride);
    }
    glNamedBufferSubData(buffer_.name(), 0, static_cast<GLsizeiptr>(bytes), data);
  }
  std::size_t capacity() const { return capacity_; }

 private:
  Buffer buffer_;
  std::size_t capacity_ = 0;
};

}  // namespace littoral::gl
