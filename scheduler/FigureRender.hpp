#pragma once
/// \file FigureRender.hpp
/// A figure as the gnuplot data file and script that draw it. No plotting code of our own:
/// the data file holds the stored values (shortest round-trip decimal, NaN for a missing
/// point so that gnuplot breaks the line there: a gap, never a zero) and the script styles
/// and lays them out.

#include <string>

#include "scheduler/FigureData.hpp"
#include "scheduler/FigureSpec.hpp"

namespace rotorsweep::sched {

/// How many of a figure's points have every value drawn, and why the others do not.
struct FigureCounts {
  std::size_t points = 0;        ///< study points the figure selects (its "where")
  std::size_t drawn = 0;         ///< with x and every y a number
  std::size_t not_computed = 0;  ///< pending
  std::size_t failed = 0;        ///< failed or timed out
  std::size_t no_value = 0;      ///< ok, but some value of the figure is NULL or not a number
  std::size_t missing() const { return not_computed + failed + no_value; }
};

/// The data file, script and caption of one figure.
struct RenderedFigure {
  std::string data;     ///< text of NAME.dat
  std::string script;   ///< text of NAME.gp (run from its directory)
  std::string caption;  ///< "22 of 22 points drawn" or "... 3 missing, shown as gaps (...)"
  FigureCounts counts;
};

/// Renders `figure` for the image format "png", "svg" or "pdf"; the files are named
/// `figure.name` + ".dat" / ".gp" / "." + format and live in one directory.
RenderedFigure render_figure(const FigureSpec& figure, const Study& study, const FigureData& data,
                             const std::string& format);

/// The shortest decimal that reads back to `v` ("NaN" for NaN; "0" for -0).
std::string figure_number(double v);

}  // namespace rotorsweep::sched
