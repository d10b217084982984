#include "core/mesh/mesh_reading.hpp"

#include <cstdlib>
#include <cstring>

namespace cagekit::reading {

std::string shown(std::string_view token, size_t max_chars) {
  std::string t(token.substr(0, max_chars));
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return t;
}

namespace {

// The token without a leading '+' (which std::from_chars does not take); false when nothing
// that can be a number is left ("", "+", "+-1").
bool number_chars(std::string_view token, const char*& first, const char*& last) {
  first = token.data(), last = first + token.size();
  const bool plus = first != last && *first == '+';
  if (plus) ++first;
  return first != last && !(plus && *first == '-');
}

}  // namespace

bool parse_double(std::string_view token, double& value) {
  const char *first, *last;
  if (!number_chars(token, first, last)) return false;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (end != last) return false;
  if (ec == std::errc::result_out_of_range) {  // strtod's answer: +-HUGE_VAL or a tiny value
    const std::string copy(first, last);
    value = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return ec == std::errc();
}

bool parse_integer(std::string_view token, int64_t& value) {
  const char *first, *last;
  if (!number_chars(token, first, last)) return false;
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last;
}

void refuse_coordinate(double value, const std::string& path, const char* kind, int64_t number) {
  const std::string where = std::string(kind) + " " + std::to_string(number);
  if (!std::isfinite(value))
    throw Error("cannot use '" + path + "': " + where + " has a NaN or infinite coordinate");
  throw Error("cannot use '" + path + "': " + where + " has a coordinate beyond 1e150; rescale the model");
}

TokenLines::TokenLines(const Source& source, std::string_view text, char comment, long first_line)
    : source_(source), text_(text), comment_(comment), path_(source.path), next_line_(first_line) {}

bool TokenLines::next() {
  while (at_ < text_.size()) {
    line_ = next_line_++;
    const char* base = text_.data();
    if ((line_ & 0xffff) == 0) source_.report(size_t(base + at_ - source_.bytes.data()));
    const void* nl = std::memchr(base + at_, '\n', text_.size() - at_);
    const size_t eol = nl ? size_t(static_cast<const char*>(nl) - base) : text_.size();
    size_t end = eol;
    if (comment_)
      if (const void* c = std::memchr(base + at_, comment_, eol - at_)) end = size_t(static_cast<const char*>(c) - base);
    if (std::memchr(base + at_, '\0', end - at_))
      throw Error("cannot read '" + path_ + "': line " + std::to_string(line_) +
                  " holds a NUL byte (the file is binary or corrupt, not a text mesh file)");
    tokens_.clear();
    for (size_t i = at_; i < end;) {
      while (i < end && is_space(base[i])) ++i;
      const size_t start = i;
      while (i < end && !is_space(base[i])) ++i;
      if (i > start) tokens_.emplace_back(base + start, i - start);
    }
    at_ = eol + 1;
    if (!tokens_.empty()) return true;
  }
  tokens_.clear();
  return false;
}

void MeshBuilder::reserve(size_t vertices, size_t triangles) {
  xyz_.reserve(3 * vertices);
  corners_.reserve(3 * triangles);
}

Mesh MeshBuilder::take() {
  Mesh m;
  m.V = Eigen::Map<const Points>(xyz_.data(), Eigen::Index(xyz_.size() / 3), 3);
  m.F = Eigen::Map<const Triangles>(corners_.data(), Eigen::Index(corners_.size() / 3), 3);
  xyz_ = {};
  corners_ = {};
  return m;
}

}  // namespace cagekit::reading
