#include "gfx/config/input_error.h"

#include <utility>

namespace gfx::config {

namespace {

// One line, whatever the parts hold.
std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return s;
}

std::string format_what(const std::string& file, int line, const std::string& key,
                        const std::string& message) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key.empty()) s += ": " + key;
  s += ": " + message;
  return one_line(s);
}

}  // namespace

InputError::InputError(std::string file_, int line_, std::string key_, std::string message_)
    : std::runtime_error(format_what(file_, line_, key_, message_)),
      file(std::move(file_)),
      line(line_),
      key(std::move(key_)),
      message(std::move(message_)) {}

}  // namespace gfx::config
