#include "app/JsonFile.hpp"

#include <fstream>
#include <sstream>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::app {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError("", "cannot open file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw SpecError("", path + ":" + std::to_string(line) + ":" + std::to_string(col) +
                            ": malformed JSON (" + e.what() + ")");
  }
}

}  // namespace rotorsweep::app
