#include "renderers/osmesa/gl_program.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <vector>

namespace vireloc::render {
namespace {

std::string ShaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

std::string ProgramLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.data();
}

Result<GLuint> CompileShader(const std::string& name, GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = ShaderLog(shader);
    glDeleteShader(shader);
    return Status::Error(name + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                         " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

Result<std::uint32_t> BuildGlProgram(const std::string& name, const std::string& vertex_source,
                                     const std::string& fragment_source) {
  Result<GLuint> vertex = CompileShader(name, GL_VERTEX_SHADER, vertex_source);
  if (!vertex.ok()) return vertex.status();
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vertex);
  GLuint fragment = 0;
  if (!fragment_source.empty()) {
    Result<GLuint> compiled = CompileShader(name, GL_FRAGMENT_SHADER, fragment_source);
    if (!compiled.ok()) {
      glDeleteShader(*vertex);
      glDeleteProgram(program);
      return compiled.status();
    }
    fragment = *compiled;
    glAttachShader(program, fragment);
  }
  glLinkProgram(program);
  glDeleteShader(*vertex);
  if (fragment != 0) glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = ProgramLog(program);
    glDeleteProgram(program);
    return Status::Error(name + " program does not link: " + log);
  }
  return static_cast<std::uint32_t>(program);
}

int UniformLocation(std::uint32_t program, const char* uniform_name) {
  return glGetUniformLocation(program, uniform_name);
}

std::string PendingGlError() {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return "";
  char text[32];
  std::snprintf(text, sizeof(text), "GL error 0x%04x", static_cast<unsigned>(error));
  return text;
}

}  // namespace vireloc::render
