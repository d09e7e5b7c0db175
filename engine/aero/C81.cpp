#include "engine/aero/C81.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/core/SpecError.hpp"

namespace rotorsweep::aero {

namespace {

constexpr int kWidth = 7;
constexpr int kPerLine = 9;

class Reader {
 public:
  Reader(const std::string& text, std::string file, std::string pointer)
      : file_(std::move(file)), pointer_(std::move(pointer)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }
  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw SpecError(pointer_, "C81 file " + file_ + ", line " + std::to_string(line) + ", " +
                                  field + ": " + what);
  }
  /// The next line (1-based number in `number`).
  const std::string& next(int& number, const std::string& field) {
    if (pos_ >= lines_.size()) fail(static_cast<int>(lines_.size()) + 1, field, "missing line");
    number = static_cast<int>(++pos_);
    return lines_[pos_ - 1];
  }
  /// Field k (7 columns from column `start` + 7 k) of `line` as a number.
  double number(const std::string& line, int lnum, std::size_t start, const std::string& field) {
    const std::string s = start < line.size() ? line.substr(start, kWidth) : std::string();
    const auto b = s.find_first_not_of(' ');
    if (b == std::string::npos) fail(lnum, field, "missing value");
    const std::string t = s.substr(b, s.find_last_not_of(' ') - b + 1);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno != 0 || !std::isfinite(v))
      fail(lnum, field, "not a number: \"" + t + "\"");
    return v;
  }
  /// n values laid out 9 per line after 7 leading columns (the first line's leading columns
  /// hold `lead` when non-null: the angle of a row).
  std::vector<double> values(int n, const std::string& what, double* lead, int& first_line) {
    std::vector<double> v;
    int lnum = 0;
    for (int k = 0; k < n; ++k) {
      if (k % kPerLine == 0) {
        const std::string& line = next(lnum, what);
        if (k == 0) first_line = lnum;
        current_ = &line;
        if (k == 0 && lead) *lead = number(line, lnum, 0, "angle of " + what);
      }
      const std::size_t start = kWidth * (1 + k % kPerLine);
      v.push_back(number(*current_, lnum, start, "value " + std::to_string(k + 1) + " of " + what));
    }
    return v;
  }
  CoefficientTable table(int nm, int na, const std::string& name) {
    CoefficientTable t;
    int first = 0;
    t.mach = values(nm, "the Mach numbers of the " + name + " table", nullptr, first);
    for (std::size_t j = 1; j < t.mach.size(); ++j)
      if (!(t.mach[j] > t.mach[j - 1]))
        fail(first, "Mach " + std::to_string(j + 1) + " of the " + name + " table",
             "Mach numbers must increase");
    for (int i = 0; i < na; ++i) {
      double a = 0.0;
      const std::string row = "row " + std::to_string(i + 1) + " of the " + name + " table";
      t.values.push_back(values(nm, row, &a, first));
      if (!t.alpha_deg.empty() && !(a > t.alpha_deg.back()))
        fail(first, "angle of " + row, "angles must increase");
      if (a < -180.0 || a > 180.0) fail(first, "angle of " + row, "outside -180..180 deg");
      t.alpha_deg.push_back(a);
    }
    return t;
  }

 private:
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
  const std::string* current_ = nullptr;
  std::string file_, pointer_;
};

}  // namespace

AirfoilTable parse_c81(const std::string& text, const std::string& file,
                       const std::string& pointer) {
  Reader r(text, file, pointer);
  int lnum = 0;
  const std::string& head = r.next(lnum, "the header");
  const char* names[] = {"NML", "NAL", "NMD", "NAD", "NMM", "NAM"};
  int n[6];
  for (int k = 0; k < 6; ++k) {
    const std::size_t c = 30 + 2 * k;
    const std::string s = c < head.size() ? head.substr(c, 2) : std::string();
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || s.find_first_not_of(' ') == std::string::npos || *end != '\0' || v < 1)
      r.fail(lnum, names[k],
             "a count >= 1 expected in columns " + std::to_string(c + 1) + "-" +
                 std::to_string(c + 2) + ", found \"" + s + "\"");
    n[k] = static_cast<int>(v);
  }
  std::string name = head.substr(0, std::min<std::size_t>(30, head.size()));
  name.erase(name.find_last_not_of(' ') + 1);
  CoefficientTable cl = r.table(n[0], n[1], "lift");
  CoefficientTable cd = r.table(n[2], n[3], "drag");
  CoefficientTable cm = r.table(n[4], n[5], "moment");
  return AirfoilTable(name, std::move(cl), std::move(cd), std::move(cm));
}

AirfoilTable read_c81(const std::string& path, const std::string& pointer) {
  std::ifstream in(path);
  if (!in) throw SpecError(pointer, "C81 file " + path + " cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_c81(ss.str(), path, pointer);
}

}  // namespace rotorsweep::aero
