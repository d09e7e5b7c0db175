#pragma once
/// \file JsonFile.hpp
/// Reading a JSON document from a file with errors a user can act on.

#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::app {

/// Parses `path`. Throws rotorsweep::SpecError with pointer "" and a message naming the file
/// and, for malformed JSON, the line and column of the error.
nlohmann::json read_json_file(const std::string& path);

}  // namespace rotorsweep::app
