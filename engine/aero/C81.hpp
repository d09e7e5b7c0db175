#pragma once
/// \file C81.hpp
/// Reader of the C81 airfoil-table format of the comprehensive rotor codes (fixed columns):
///
///   line 1     airfoil name (columns 1-30), then six 2-digit counts NML NAL NMD NAD NMM NAM
///              (Mach numbers and angles of the lift, drag and moment tables; columns 31-42)
///   per table  the Mach numbers: 7 blank columns, then 9 fields of 7 columns per line
///              (continuation lines the same way when there are more than 9);
///              one row per angle: the angle (deg) in columns 1-7, then 9 values of 7 columns,
///              continuation lines as above
///   tables in the order lift, drag, moment.
/// Fields may also be separated by blanks (they are read as 7-column fields, so values
/// running together with a minus sign are read correctly). Errors name the file, the line
/// (1-based) and the field ("NML", "Mach 3 of the drag table", "angle of row 12 of the
/// moment table", ...) and are thrown as SpecError at `pointer` (exit code 2).

#include <string>

#include "engine/aero/AirfoilTable.hpp"

namespace rotorsweep::aero {

/// Parses C81 text; `file` names it in errors. Throws SpecError at `pointer`.
AirfoilTable parse_c81(const std::string& text, const std::string& file,
                       const std::string& pointer);

/// Reads and parses a C81 file. Throws SpecError at `pointer` (also when it cannot be read).
AirfoilTable read_c81(const std::string& path, const std::string& pointer);

}  // namespace rotorsweep::aero
