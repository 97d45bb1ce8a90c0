// The CSV time series of a mission run, read back (issue 8, "what a run leaves"): the file
// mission.csv_log writes, one row per cycle, 'cycle,time_s' then the logged columns. Unquoted
// cells are numbers (empty: absent that cycle), quoted cells are text ("" inside is a quote).
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace agarre::mission {

struct SeriesTable {
  std::string file;
  std::vector<std::string> columns;
  // Column-major, one entry per row: the number (NaN when empty or text) and the text (empty
  // for numbers).
  std::vector<std::vector<double>> numbers;
  std::vector<std::vector<std::string>> texts;
  // False where the cell was empty (the value absent that cycle), so that a written "nan" is
  // told apart from an absent value.
  std::vector<std::vector<bool>> present;

  std::size_t rows() const { return numbers.empty() ? 0 : numbers.front().size(); }
  // The column's index, or -1 when the file has no such column.
  int column(std::string_view name) const;
  bool has(std::string_view name) const { return column(name) >= 0; }
};

// The table, or a sentence naming the file and line of the first problem ("series.csv:12: ...").
std::variant<SeriesTable, std::string> parse_series_csv(std::string_view text, const std::string& file);
std::variant<SeriesTable, std::string> read_series_csv(const std::string& file);
// The same for a series whose writer was stopped mid-row (series.csv.partial after a kill):
// whatever follows the last line end is left out.
std::variant<SeriesTable, std::string> read_series_csv_whole_rows(const std::string& file);

}  // namespace agarre::mission
