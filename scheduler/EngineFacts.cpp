/// \file EngineFacts.cpp
#include "scheduler/EngineFacts.hpp"

namespace rotorsweep::sched {
namespace {

std::string text_of(const nlohmann::json& object, const char* name) {
  if (!object.is_object()) return "";
  const auto it = object.find(name);
  if (it == object.end() || it->is_null()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

}  // namespace

std::shared_ptr<const EngineFacts> EngineFacts::from_info(const nlohmann::json& info) {
  auto f = std::make_shared<EngineFacts>();
  f->version = text_of(info, "version");
  f->git_commit = text_of(info, "git_commit");
  if (info.is_object()) {
    const auto dirty = info.find("git_dirty");
    if (dirty != info.end() && dirty->is_boolean()) f->git_dirty = dirty->get<bool>() ? 1 : 0;
    if (dirty != info.end() && dirty->is_number_integer()) f->git_dirty = dirty->get<int>();
  }
  f->compiler = text_of(info, "compiler");
  f->cxx_flags = text_of(info, "cxx_flags");
  f->build_type = text_of(info, "build_type");
  const nlohmann::json libs = info.is_object() ? info.value("libraries", nlohmann::json::object())
                                               : nlohmann::json::object();
  f->eigen_version = text_of(libs, "eigen");
  f->sundials_version = text_of(libs, "sundials");
  f->nlohmann_json_version = text_of(libs, "nlohmann_json");
  f->info_json = info.dump();
  return f;
}

}  // namespace rotorsweep::sched
