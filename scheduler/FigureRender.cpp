/// \file FigureRender.cpp
#include "scheduler/FigureRender.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "scheduler/CanonicalJson.hpp"

namespace rotorsweep::sched {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// More curves than this in one panel: no key (it would hide the plot).
constexpr std::size_t kMaxKeyEntries = 24;

/// A value as a legend shows it: strings without quotes.
std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return figure_number(v.get<double>());
  return v.dump();
}

double axis_number(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return kNaN;
}

/// A gnuplot double-quoted string ("\n" inside stays a line break).
std::string gp_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  return out + "\"";
}

struct Block {
  std::size_t panel = 0;
  nlohmann::json series;  ///< array of series axis values
  std::vector<const FigurePoint*> points;
};

struct RefBlock {
  const FigureReference* ref = nullptr;
  nlohmann::json where;  ///< the where of its points
  std::vector<const ReferencePoint*> points;
};

/// Text broken into lines of at most `width` characters at spaces.
std::string wrapped(const std::string& text, std::size_t width) {
  std::string out, line, word;
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += (out.empty() ? "" : "\n") + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + (out.empty() || line.empty() ? "" : "\n") + line;
}

std::string where_text(const nlohmann::json& where, const std::string& skip) {
  std::string out;
  for (const auto& [k, v] : where.items()) {
    if (k == skip) continue;
    out += (out.empty() ? "" : ", ") + k + "=" + value_text(v);
  }
  return out;
}

}  // namespace

std::string figure_number(double v) {
  if (std::isnan(v)) return "NaN";
  if (v == 0.0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

RenderedFigure render_figure(const FigureSpec& fig, const Study& study, const FigureData& data,
                             const std::string& format) {
  RenderedFigure out;
  std::map<std::string, std::size_t> output_index;
  for (std::size_t o = 0; o < study.outputs().size(); ++o)
    output_index[study.outputs()[o].name] = o;
  std::vector<std::size_t> y_index;
  for (const std::string& y : fig.y) y_index.push_back(output_index.at(fig.y.empty() ? "" : y));
  const auto x_of = [&](const FigurePoint& p) {
    return fig.x_is_axis ? axis_number(p.axes.at(fig.x)) : p.values[output_index.at(fig.x)];
  };

  // Panels in order of first appearance (the study's nested-loop order), then blocks.
  std::vector<nlohmann::json> panels;
  std::map<std::string, std::size_t> panel_of;
  std::vector<Block> blocks;
  std::map<std::string, std::size_t> block_of;
  FigureCounts& counts = out.counts;
  for (const FigurePoint& p : data.points) {
    if (!figure_conditions_hold(study, fig.where, p.axes)) continue;
    ++counts.points;
    if (p.state == PointState::pending) {
      ++counts.not_computed;
    } else if (p.state == PointState::failed) {
      ++counts.failed;
    } else {
      bool all = !std::isnan(x_of(p));
      for (std::size_t y : y_index) all = all && !std::isnan(p.values[y]);
      ++(all ? counts.drawn : counts.no_value);
    }
    const nlohmann::json panel = fig.panels.empty() ? nlohmann::json() : p.axes.at(fig.panels);
    const std::string pk = canonical_json(panel);
    auto pit = panel_of.find(pk);
    if (pit == panel_of.end()) {
      pit = panel_of.emplace(pk, panels.size()).first;
      panels.push_back(panel);
    }
    nlohmann::json series = nlohmann::json::array();
    for (const std::string& s : fig.series) series.push_back(p.axes.at(s));
    const std::string bk = std::to_string(pit->second) + "|" + canonical_json(series);
    auto bit = block_of.find(bk);
    if (bit == block_of.end()) {
      bit = block_of.emplace(bk, blocks.size()).first;
      blocks.push_back({pit->second, series, {}});
    }
    blocks[bit->second].points.push_back(&p);
  }
  if (panels.empty()) panels.emplace_back();  // no points: one empty panel

  // Reference sets, split by the where of their points.
  std::vector<RefBlock> refs;
  for (const FigureReference& r : fig.references) {
    std::map<std::string, std::size_t> by_where;
    for (const ReferencePoint& p : r.points) {
      const std::string k = canonical_json(p.where);
      auto it = by_where.find(k);
      if (it == by_where.end()) {
        it = by_where.emplace(k, refs.size()).first;
        refs.push_back({&r, p.where, {}});
      }
      refs[it->second].points.push_back(&p);
    }
  }

  std::ostringstream caption;
  caption << counts.drawn << " of " << counts.points << " points drawn";
  if (counts.missing() > 0) {
    caption << "; " << counts.missing() << " missing, shown as gaps (";
    std::string parts;
    const auto part = [&](std::size_t n, const char* what) {
      if (n == 0) return;
      parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    };
    part(counts.not_computed, "not computed");
    part(counts.failed, "failed");
    part(counts.no_value, "without a value");
    caption << parts << ")";
  }
  out.caption = caption.str();

  // Data file: one gnuplot index per block.
  std::ostringstream dat;
  dat << "# rotorsweep figure \"" << fig.name << "\" of study \"" << study.name()
      << "\": " << fig.title << "\n# " << out.caption << "\n"
      << "# Each block (gnuplot \"index N\", blocks separated by two blank lines) is one "
         "computed curve or one set of reference points.\n"
      << "# NaN: no value at that point (not computed, failed, or NULL); gnuplot leaves a gap "
         "there.\n";
  std::size_t index = 0;
  std::vector<std::size_t> block_index(blocks.size()), ref_index(refs.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& bl = blocks[b];
    if (index > 0) dat << "\n\n";
    block_index[b] = index;
    dat << "# index " << index++ << ": computed";
    if (!fig.panels.empty()) dat << ", panel " << fig.panels << "=" << value_text(panels[bl.panel]);
    for (std::size_t s = 0; s < fig.series.size(); ++s)
      dat << ", " << fig.series[s] << "=" << value_text(bl.series[s]);
    dat << "\n# " << fig.x;
    for (const std::string& y : fig.y) dat << "\t" << y;
    dat << "\tpoint_index\tstatus\n";
    for (const FigurePoint* p : bl.points) {
      const bool ok = p->state == PointState::ok;
      dat << figure_number(ok || fig.x_is_axis ? x_of(*p) : kNaN);
      for (std::size_t y : y_index) dat << "\t" << figure_number(ok ? p->values[y] : kNaN);
      dat << "\t" << p->index << "\t"
          << (ok                               ? "ok"
              : p->state == PointState::failed ? "failed"
                                               : "not_computed")
          << "\n";
    }
  }
  for (std::size_t r = 0; r < refs.size(); ++r) {
    const RefBlock& rb = refs[r];
    if (index > 0) dat << "\n\n";
    ref_index[r] = index;
    dat << "# index " << index++ << ": reference \"" << rb.ref->label << "\" (" << rb.ref->file;
    if (!rb.ref->trust.empty()) dat << ", trust " << rb.ref->trust;
    dat << "), values of " << rb.ref->output;
    if (!rb.where.empty()) dat << ", " << where_text(rb.where, "");
    dat << "\n# " << fig.x << "\t" << rb.ref->output << "\tcsv_row\n";
    for (const ReferencePoint* p : rb.points) {
      dat << figure_number(p->x) << "\t" << figure_number(p->y) << "\t" << p->csv_line << "\n";
    }
  }
  out.data = dat.str();

  // Script.
  const std::size_t n = panels.size();
  const std::size_t cols = n <= 3 ? n : 3, rows = (n + cols - 1) / cols;
  std::ostringstream gp;
  const std::string dat_name = fig.name + ".dat";
  gp << "# made by `rotorsweep plot` from study \"" << study.name() << "\"; edit and run `gnuplot "
     << fig.name << ".gp` in this directory.\n";
  // Curves per panel (the key of a multi-panel figure goes below each panel, in two columns).
  std::size_t key_entries = 0;
  for (std::size_t pi = 0; pi < n; ++pi) {
    std::size_t k = 0;
    for (const Block& b : blocks) k += b.panel == pi ? fig.y.size() : 0;
    key_entries = std::max(key_entries, k + refs.size());
  }
  const bool key_below = n > 1 && key_entries <= kMaxKeyEntries;
  const int width = static_cast<int>(n > 1 ? 520 * cols : 900);
  const int height = static_cast<int>(
      (360 + (key_below ? 9 * static_cast<int>(key_entries + 1) : 0)) * static_cast<int>(rows) +
      100);
  if (format == "svg") {
    gp << "set terminal svg size " << width << "," << height
       << " noenhanced font \"Sans,11\" background \"white\"\n";
  } else if (format == "pdf") {
    gp << "set terminal pdfcairo size " << width / 100.0 << "in," << height / 100.0
       << "in noenhanced font \"Sans,9\"\n";
  } else {
    gp << "set terminal pngcairo size " << width << "," << height
       << " noenhanced font \"Sans,10\"\n";
  }
  gp << "set output " << gp_string(fig.name + "." + format) << "\n";
  gp << "set grid\nset key " << (key_below ? "below maxcols 2" : "outside right top")
     << " samplen 2\n";
  gp << "set xlabel " << gp_string(fig.x_label) << "\nset ylabel " << gp_string(fig.y_label)
     << "\n";
  if (fig.log_x) gp << "set logscale x\n";
  if (fig.log_y) gp << "set logscale y\n";
  std::string title = fig.title + "\n" + out.caption;
  if (fig.source.is_object() && fig.source.contains("paper")) {
    title += "\n" + wrapped("reference: " + fig.source.value("paper", std::string()) +
                                (fig.source.contains("figure")
                                     ? ", " + fig.source.value("figure", std::string())
                                     : ""),
                            static_cast<std::size_t>(width / 8));
  }
  if (n > 1) {
    gp << "set multiplot layout " << rows << "," << cols << " title " << gp_string(title) << "\n";
  } else {
    gp << "set title " << gp_string(title) << "\n";
  }
  for (std::size_t pi = 0; pi < n; ++pi) {
    std::vector<std::string> items;
    bool any_finite = false;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (blocks[b].panel != pi) continue;
      for (const FigurePoint* p : blocks[b].points) {
        if (p->state != PointState::ok || std::isnan(x_of(*p))) continue;
        for (std::size_t y : y_index) any_finite = any_finite || !std::isnan(p->values[y]);
      }
      for (std::size_t k = 0; k < fig.y.size(); ++k) {
        std::string t;
        if (fig.y.size() > 1) t = fig.y[k];
        for (std::size_t s = 0; s < fig.series.size(); ++s) {
          t += (t.empty() ? "" : ", ") + fig.series[s] + "=" + value_text(blocks[b].series[s]);
        }
        if (t.empty()) t = fig.y[k];
        items.push_back(gp_string(dat_name) + " index " + std::to_string(block_index[b]) +
                        " using 1:" + std::to_string(k + 2) +
                        " with linespoints pt 7 ps 0.6 title " + gp_string(t));
      }
    }
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const nlohmann::json& w = refs[r].where;
      if (!fig.panels.empty() && w.contains(fig.panels) &&
          !same_json_value(w.at(fig.panels), panels[pi])) {
        continue;
      }
      any_finite = true;
      std::size_t ref_number = 0;
      for (std::size_t k = 0; k < fig.references.size(); ++k) {
        if (&fig.references[k] == refs[r].ref) ref_number = k;
      }
      std::string t = refs[r].ref->label;
      const std::string wt = where_text(w, fig.panels);
      if (!wt.empty()) t += ", " + wt;
      items.push_back(gp_string(dat_name) + " index " + std::to_string(ref_index[r]) +
                      " using 1:2 with points pt " + std::to_string(6 + 2 * (ref_number % 4)) +
                      " ps 1.3 lc rgb \"black\" title " + gp_string(t));
    }
    if (n > 1) {
      gp << "set title " << gp_string(fig.panels + " = " + value_text(panels[pi])) << "\n";
    }
    if (!any_finite) {
      gp << "set xrange [0:1]\nset yrange [0:1]\n"
         << "set label 1 \"no values to draw\" at graph 0.5, graph 0.5 center\n";
      items.push_back("NaN notitle");
    }
    if (items.size() > kMaxKeyEntries) {
      gp << "set key off  # " << items.size() << " curves: too many for a key\n";
    }
    gp << "plot ";
    for (std::size_t k = 0; k < items.size(); ++k) gp << (k ? ", \\\n     " : "") << items[k];
    gp << "\n";
    if (!any_finite) gp << "unset label 1\nset autoscale x\nset autoscale y\n";
    if (items.size() > kMaxKeyEntries) gp << "set key on\n";
  }
  if (n > 1) gp << "unset multiplot\n";
  out.script = gp.str();
  return out;
}

}  // namespace rotorsweep::sched
