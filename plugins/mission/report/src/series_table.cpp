// Reads mission.csv_log's files (series_table.hpp): a small RFC 4180 reader that keeps the line
// each record starts on, so that every complaint names it.
#include "agarre/mission/series_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace agarre::mission {
namespace {

struct Cell {
  std::string text;
  bool quoted = false;
};

// Splits the next record starting at `at` (which it advances past the record's end). Returns an
// error sentence for an unterminated quote or text after a closing quote; `line` counts lines.
std::string next_record(std::string_view text, std::size_t& at, int& line, std::vector<Cell>& cells) {
  cells.assign(1, Cell{});
  bool in_quotes = false, after_quote = false;
  const int start_line = line;
  while (at < text.size()) {
    const char c = text[at++];
    if (in_quotes) {
      if (c == '"') {
        if (at < text.size() && text[at] == '"') {
          cells.back().text += '"';
          ++at;
        } else {
          in_quotes = false;
          after_quote = true;
        }
      } else {
        if (c == '\n') ++line;  // a text cell may hold a line break
        cells.back().text += c;
      }
      continue;
    }
    if (c == ',') {
      cells.emplace_back();
      after_quote = false;
    } else if (c == '\n') {
      ++line;
      return {};
    } else if (c == '\r') {
      continue;
    } else if (c == '"' && cells.back().text.empty() && !cells.back().quoted) {
      in_quotes = true;
      cells.back().quoted = true;
    } else if (after_quote) {
      return std::to_string(start_line) + ": text after the closing quote of field " + std::to_string(cells.size());
    } else {
      cells.back().text += c;
    }
  }
  if (in_quotes) return std::to_string(start_line) + ": a quoted field is not closed before the end of the file";
  return {};
}

bool parse_number(const std::string& s, double& out) {
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno != ERANGE;
}

}  // namespace

int SeriesTable::column(std::string_view name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

std::variant<SeriesTable, std::string> parse_series_csv(std::string_view text, const std::string& file) {
  SeriesTable table;
  table.file = file;
  std::size_t at = 0;
  int line = 1;
  std::vector<Cell> cells;
  if (text.empty()) return file + ":1: empty file (expected the header 'cycle,time_s,...')";
  if (auto e = next_record(text, at, line, cells); !e.empty()) return file + ":" + e;
  for (const auto& c : cells) table.columns.push_back(c.text);
  if (table.columns.size() < 2 || table.columns[0] != "cycle" || table.columns[1] != "time_s")
    return file + ":1: the header must start with 'cycle,time_s' (a mission.csv_log file), found '" +
           std::string(text.substr(0, std::min<std::size_t>(text.find('\n'), 60))) + "'";
  for (std::size_t k = 0; k < table.columns.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (table.columns[j] == table.columns[k]) return file + ":1: column '" + table.columns[k] + "' appears twice";
  table.numbers.assign(table.columns.size(), {});
  table.texts.assign(table.columns.size(), {});
  table.present.assign(table.columns.size(), {});
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  while (at < text.size()) {
    const int record_line = line;
    if (auto e = next_record(text, at, line, cells); !e.empty()) return file + ":" + e;
    if (cells.size() == 1 && cells[0].text.empty() && !cells[0].quoted) continue;  // a blank line
    if (cells.size() != table.columns.size())
      return file + ":" + std::to_string(record_line) + ": " + std::to_string(cells.size()) + " fields, the header has " +
             std::to_string(table.columns.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double value = nan;
      if (!cells[k].quoted && !cells[k].text.empty() && !parse_number(cells[k].text, value))
        return file + ":" + std::to_string(record_line) + ": column '" + table.columns[k] + "': '" + cells[k].text +
               "' is not a number (text cells are quoted)";
      if (k < 2 && !std::isfinite(value))
        return file + ":" + std::to_string(record_line) + ": column '" + table.columns[k] + "' needs a number on every row";
      table.numbers[k].push_back(value);
      table.texts[k].push_back(cells[k].quoted ? cells[k].text : std::string());
      table.present[k].push_back(cells[k].quoted || !cells[k].text.empty());
    }
  }
  return table;
}

std::variant<SeriesTable, std::string> read_series_csv(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return file + ": cannot open the time series (no such file, or not readable)";
  std::ostringstream text;
  text << in.rdbuf();
  return parse_series_csv(text.str(), file);
}

std::variant<SeriesTable, std::string> read_series_csv_whole_rows(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return file + ": cannot open the time series (no such file, or not readable)";
  std::ostringstream text;
  text << in.rdbuf();
  std::string whole = text.str();
  whole.resize(whole.rfind('\n') == std::string::npos ? 0 : whole.rfind('\n') + 1);  // a row cut by the kill is dropped
  return parse_series_csv(whole, file);
}

}  // namespace agarre::mission
