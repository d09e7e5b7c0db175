/// \file fuzz_cli_test.cpp
/// A deterministic mutation fuzzer over the job and study entry points of the real binary
/// (issue 9): seeds are the repository's example jobs and studies and the findings kept in
/// tests/fuzz; each mutant is given to `validate` (jobs and studies) and `run --dry-run`
/// (studies). Every run must end by itself with exit code 0, 1 or 2 (never a signal), and an
/// exit 2 must print a message naming a JSON pointer. ROTORSWEEP_FUZZ_MUTANTS sets the number
/// of mutants (default 120: about 10 s in CI); ROTORSWEEP_FUZZ_SEED another sequence.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <regex>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

namespace fs = std::filesystem;

struct Seed {
  std::string name;
  std::string text;
  bool study = false;
};

std::vector<Seed> seeds() {
  std::vector<Seed> out;
  for (const char* folder : {"/studies", "/studies/examples", "/tests/fuzz"}) {
    const fs::path dir = std::string(ROTORSWEEP_SOURCE_DIR) + folder;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // a deterministic order
    for (const fs::path& f : files) {
      const std::string text = Child::slurp(f.string());
      out.push_back(
          {f.filename().string(), text, text.find("rotorsweep.study/1") != std::string::npos});
    }
  }
  return out;
}

/// Every node of a document by pointer.
void pointers(const nlohmann::json& j, const std::string& at, std::vector<std::string>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      std::string t;
      for (char c : k)
        t += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
      pointers(v, at + "/" + t, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) pointers(j[i], at + "/" + std::to_string(i), out);
  }
}

nlohmann::json odd_value(std::mt19937_64& rng) {
  switch (rng() % 14) {
    case 0:
      return nullptr;
    case 1:
      return true;
    case 2:
      return -1;
    case 3:
      return 0;
    case 4:
      return 1e308;
    case 5:
      return -1.7e308;
    case 6:
      return std::numeric_limits<std::uint64_t>::max();
    case 7:
      return std::numeric_limits<std::int64_t>::min();
    case 8:
      return "";
    case 9:
      return std::string(5000, 'x');
    case 10:
      return nlohmann::json::array();
    case 11:
      return nlohmann::json::object();
    case 12:
      return 2.0;
    default: {
      nlohmann::json deep = 1;
      for (int i = 0; i < 80; ++i) deep = nlohmann::json::array({deep});
      return deep;
    }
  }
}

/// One mutant of `text`: a structural change of its JSON (a value replaced, a member removed
/// or added, a pointer-like string) or a change of the bytes (truncation, a flipped or inserted
/// byte, a NUL, a duplicated member, a huge number).
std::string mutate(const std::string& text, std::mt19937_64& rng) {
  const std::size_t kind = rng() % 10;
  if (kind < 6) {
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded()) return text.substr(0, rng() % (text.size() + 1));
    std::vector<std::string> at;
    pointers(doc, "", at);
    const nlohmann::json::json_pointer p(at[rng() % at.size()]);
    switch (kind) {
      case 0:
      case 1:
        if (p.empty()) return odd_value(rng).dump();
        doc[p] = odd_value(rng);
        break;
      case 2:
        if (!p.empty())
          doc[p.parent_pointer()].erase(doc[p.parent_pointer()].is_object()
                                            ? doc[p.parent_pointer()].find(p.back())
                                            : doc[p.parent_pointer()].begin());
        break;
      case 3:
        if (doc[p].is_object()) doc[p]["unknown_" + std::to_string(rng() % 100)] = odd_value(rng);
        break;
      case 4: {
        static const char* kPaths[] = {"/rotor/blade/1e9", "/-",        "/x/99999999",  "", "/a~2b",
                                       "../../etc/passwd", "/dev/zero", "/condition/CT"};
        doc[p] = kPaths[rng() % 8];
        break;
      }
      default:
        if (doc[p].is_number()) doc[p] = doc[p].get<double>() * -1e300;
        break;
    }
    return doc.dump();
  }
  std::string out = text;
  const std::size_t pos = out.empty() ? 0 : rng() % out.size();
  switch (kind) {
    case 6:
      return out.substr(0, pos);
    case 7:
      if (!out.empty()) out[pos] = static_cast<char>(rng() % 256);
      return out;
    case 8:
      return out.insert(pos, rng() % 2 ? std::string(1, '\0') : std::string("1e999"));
    default: {
      const std::size_t brace = out.find('{');
      if (brace == std::string::npos) return out;
      return out.insert(brace + 1, R"("schema":"rotorsweep.job/1",)");  // maybe a duplicate
    }
  }
}

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v ? std::strtoull(v, nullptr, 10) : fallback;
}

TEST(FuzzCli, MutantsOfTheExamplesNeverCrashAndNameAPointer) {
  const std::vector<Seed> all = seeds();
  ASSERT_GE(all.size(), 8u) << "the examples and tests/fuzz seeds are part of the repository";
  Workdir w;
  // Bases by $ref resolve inside the working directory: the examples are copied there.
  fs::create_directories(w.path("examples"));
  for (const auto& e :
       fs::directory_iterator(std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples")) {
    fs::copy_file(e.path(), w.path("examples/" + e.path().filename().string()));
  }
  std::mt19937_64 rng(env_or("ROTORSWEEP_FUZZ_SEED", 9));
  const std::uint64_t mutants = env_or("ROTORSWEEP_FUZZ_MUTANTS", 120);
  // A pointer: "/" alone or "/token/..." at the start or after blank or '(' and before ": ".
  const std::regex pointer(R"((^|[\s(])/[^\s]*: )");
  for (std::uint64_t m = 0; m < mutants; ++m) {
    const Seed& seed = all[rng() % all.size()];
    std::string text = mutate(seed.text, rng);
    if (rng() % 3 == 0) text = mutate(text, rng);  // some mutants of mutants
    const std::string file = "m.json";             // relative: file names never look like pointers
    w.write(file, text);
    std::vector<std::vector<std::string>> commands = {{"validate", file}};
    if (seed.study) commands.push_back({"run", file, "--dry-run", "--db", "m.sqlite"});
    for (const auto& args : commands) {
      auto child = w.start(args);
      int code = -1;
      try {
        code = child->wait(std::chrono::seconds(60));
      } catch (const std::exception&) {
        ADD_FAILURE() << args[0] << " hung on a mutant of " << seed.name << ":\n"
                      << text.substr(0, 400);
        continue;
      }
      const std::string err = child->err();
      EXPECT_TRUE(code == 0 || code == 1 || code == 2)
          << args[0] << " exit " << code << " on a mutant of " << seed.name << ":\n"
          << text.substr(0, 400) << "\nstderr: " << err;
      if (code == 2) {
        EXPECT_TRUE(std::regex_search(err, pointer))
            << args[0] << ": no JSON pointer in the message for a mutant of " << seed.name << ":\n"
            << text.substr(0, 400) << "\nstderr: " << err;
      }
    }
    EXPECT_FALSE(fs::exists(w.path("m.sqlite"))) << "a dry run wrote a store";
  }
}

}  // namespace
}  // namespace rotorsweep::study_test
