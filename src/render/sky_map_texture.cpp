#include "render/sky_map_texture.hpp"

#include "core/check.hpp"

namespace littoral::render {

gl::Texture upload_sky_map(const radiometry::SkyMap& map) {
  LITTORAL_CHECK(map.channels() == 1 || map.channels() == 3, "a one- or three-channel sky map");
  const bool rgb = map.channels() == 3;
  gl::Texture texture = gl::Texture::create(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(texture.name(), 1, rgb ? GL_RGB32F : GL_R32F, map.size(), map.size());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int face = 0; face < 6; ++face) {
    glTextureSubImage3D(texture.name(), 0, 0, 0, face, map.size(), map.size(), 1, rgb ? GL_RGB : GL_RED,
                        GL_FLOAT, map.face(face).data());
  }
  glTextureParameteri(texture.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  return texture;
}

}  // namespace littoral::render
