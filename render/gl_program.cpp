#include "render/gl_program.hpp"

#include <stdexcept>
#include <vector>

#include "render/shader_sources.hpp"

namespace cagekit::render {
namespace {

GLuint compile(GLenum type, const char* name) {
  const char* src = shader_source(name);
  if (!src) throw std::runtime_error(std::string("unknown shader ") + name);
  // Comments may precede #version in the files; drivers want #version first, so skip them.
  std::string text = src;
  const size_t v = text.find("#version");
  if (v != std::string::npos) text = text.substr(v);
  const char* p = text.c_str();
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(size_t(n) + 1, '\0');
    glGetShaderInfoLog(s, n, nullptr, log.data());
    glDeleteShader(s);
    throw std::runtime_error(std::string("shader ") + name + ": " + log.data());
  }
  return s;
}

}  // namespace

Program::Program(const char* vertex_name, const char* fragment_name) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex_name);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_name);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(size_t(n) + 1, '\0');
    glGetProgramInfoLog(id_, n, nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw std::runtime_error(std::string("program ") + vertex_name + " + " + fragment_name + ": " + log.data());
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

}  // namespace cagekit::render
