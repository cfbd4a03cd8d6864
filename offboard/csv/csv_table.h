// offboard/csv/csv_table.h — the one reader of the project's CSV files.
//
// Owns how every tool reads the files the others write: hrp2-rt's tick log,
// hrp2-mpc's cycle log, the simulator's ground truth, target schedules and
// identification logs (hrp2-launch's judge, hrp2-render, hrp2-sysid), and the
// comma-separated numbers of a --target flag. The format: a header row that
// names the columns, then one row of cells per line, split on ',' (the
// project's files never quote), each cell trimmed of spaces and a '\r';
// blank lines are skipped. A row with another cell count than the header is
// an error naming the file and the line, except a last line cut short (a
// log whose writer was killed), which is dropped unless the caller asks for
// it to be an error. Columns are found by name; a cell is read as text or
// as a number. Errors are one line, starting with the file's path. Reads
// the whole file at once; not for the RT path.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rt/core/error.h"

namespace hrp2::csv {

// The cells of one line, trimmed (views into `line`).
std::vector<std::string_view> splitLine(std::string_view line);

// A whole cell as a number (decimal, or inf / nan as printf writes them; an
// optional leading '+'); nullopt for text, an empty cell or trailing
// characters. Callers that need a finite value check it.
std::optional<double> parseNumber(std::string_view cell);

struct ReadOptions {
  bool drop_cut_last_line = true;  // false: a short last line is an error too
  // true: a file without data rows is "PATH: no data rows (header only)";
  // false: an empty table, for callers that name missing columns first.
  bool require_rows = true;
};

class CsvTable {
 public:
  static Expected<CsvTable> read(const std::string& path, const ReadOptions& options = {});

  // Index of the column `name`, or "PATH: missing column 'NAME'".
  Expected<int> column(const std::string& name) const;
  int columns() const { return static_cast<int>(header_.size()); }
  std::string_view name(int col) const { return header_[static_cast<std::size_t>(col)]; }

  std::size_t rows() const { return lines_.size(); }
  // The cell as a number (parseNumber), NaN where it is not one.
  double at(std::size_t row, int col) const { return values_[index(row, col)]; }
  std::string_view text(std::size_t row, int col) const { return cells_[index(row, col)]; }

  const std::string& path() const { return path_; }
  // "PATH: line N: ", the start of a message about a row.
  std::string where(std::size_t row) const;

 private:
  std::size_t index(std::size_t row, int col) const { return row * header_.size() + static_cast<std::size_t>(col); }

  std::string path_;
  std::shared_ptr<const std::string> text_;  // the file; every view points into it
  std::vector<std::string_view> header_;
  std::vector<std::string_view> cells_;      // rows x columns, row-major
  std::vector<double> values_;               // the same cells as numbers
  std::vector<int> lines_;                   // each row's line in the file (1-based)
};

}  // namespace hrp2::csv
