#include "app/JsonFile.hpp"

#include <fstream>
#include <sstream>

#include "engine/core/SpecError.hpp"
#include "scheduler/JsonInput.hpp"

namespace rotorsweep::app {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError("", "cannot open file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return sched::parse_json_input(buffer.str(), path);
  } catch (const sched::JsonInputError& e) {
    throw SpecError(e.pointer(), e.message());
  }
}

}  // namespace rotorsweep::app
