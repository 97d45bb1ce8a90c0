#include "filestorage_fields.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "number_format.hpp"
#include "xml_errors.hpp"
#include "yaml_syntax.hpp"

namespace agarre::vision {
namespace {

std::string describe(const cv::FileNode& n) {
  if (n.isNone()) return "empty";
  if (n.isInt() || n.isReal()) return format_number(static_cast<double>(n));
  if (n.isString()) return "'" + static_cast<std::string>(n) + "'";
  if (n.isMap()) return "a map";
  if (n.isSeq()) return "a list";
  return "of an unknown type";
}

bool is_number(const cv::FileNode& n) { return n.isInt() || n.isReal(); }

// The data of a matrix node, its declared rows and cols when it has them (-1 otherwise).
struct MatrixData {
  std::vector<double> values;
  int rows = -1;
  int cols = -1;
};

std::optional<int> read_dimension(const cv::FileNode& matrix, const std::string& key, const char* dim,
                                  DiagnosticSink& sink) {
  const cv::FileNode n = matrix[dim];
  if (n.isNone()) {
    sink.error(key + " has no " + dim);
    return std::nullopt;
  }
  if (!n.isInt() || static_cast<int>(n) < 0) {
    sink.error(key + " " + dim + " is " + describe(n) + ", expected a whole number");
    return std::nullopt;
  }
  return static_cast<int>(n);
}

std::optional<MatrixData> read_matrix_data(const cv::FileNode& map, const std::string& key, DiagnosticSink& sink) {
  const cv::FileNode node = map[key];
  if (node.isNone()) {
    sink.error(key + " is missing");
    return std::nullopt;
  }
  MatrixData out;
  cv::FileNode data;
  if (node.isMap()) {
    const auto rows = read_dimension(node, key, "rows", sink);
    const auto cols = read_dimension(node, key, "cols", sink);
    if (!rows || !cols) return std::nullopt;
    out.rows = *rows;
    out.cols = *cols;
    data = node["data"];
    if (data.isNone()) {
      sink.error(key + " has no data");
      return std::nullopt;
    }
  } else if (node.isSeq()) {
    data = node;
  } else {
    sink.error(key + " is " + describe(node) + ", expected a matrix (a map with rows, cols and data)");
    return std::nullopt;
  }
  if (is_number(data)) {
    out.values.push_back(static_cast<double>(data));  // a 1x1 matrix written as a scalar
  } else if (data.isSeq()) {
    int index = 0;
    for (auto it = data.begin(); it != data.end(); ++it, ++index) {
      const cv::FileNode value = *it;
      if (!is_number(value)) {
        sink.error(key + " value " + std::to_string(index + 1) + " is " + describe(value) + ", expected a number");
        return std::nullopt;
      }
      out.values.push_back(static_cast<double>(value));
    }
  } else {
    sink.error(key + " data is " + describe(data) + ", expected a list of numbers");
    return std::nullopt;
  }
  return out;
}

}  // namespace

std::unique_ptr<cv::FileStorage> open_file_storage(const std::string& text, DiagnosticSink& sink) {
  const auto first = text.find_first_not_of(" \t\r\n");
  const char lead = first == std::string::npos ? '\0' : text[first];
  const bool add_yaml_directive = lead != '%' && lead != '<' && lead != '{';
  const std::string source = add_yaml_directive ? "%YAML:1.0\n" + text : text;
  const int line_offset = add_yaml_directive ? 1 : 0;
  if (lead == '<') {
    // OpenCV's XML parser reads past the end of some malformed documents and crashes (e.g. one
    // that ends after an attribute's '='; opencv/opencv#25946): let tinyxml2 check the markup first.
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      sink.error("malformed XML: " + describe_xml_error(doc), doc.ErrorLineNum());
      return nullptr;
    }
  }
  if (lead != '<' && lead != '{') {
    // OpenCV 4.6's YAML parser never returns on some malformed documents ("----/" then two
    // lines; a matrix whose keys lose their indentation; found by tests/fuzz/calibration_fuzz.cpp):
    // the syntax is screened first (yaml_syntax.hpp).
    if (const auto problem = yaml_syntax_problem(source)) {
      sink.error("syntax error: " + problem->what, std::max(1, problem->line - line_offset));
      return nullptr;
    }
  }
  auto fs = std::make_unique<cv::FileStorage>();
  try {
    fs->open(source, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    // Parse errors read "... in function '(LINE): what'".
    static const std::regex located(R"(\((\d{1,9})\): ([^'\n]*))");
    std::smatch m;
    const std::string what = e.what();
    if (std::regex_search(what, m, located)) {
      const int line = std::max(1, std::stoi(m[1].str()) - line_offset);
      sink.error("syntax error: " + m[2].str(), line);
    } else {
      sink.error("not a YAML, XML or JSON FileStorage document (" + e.err + ")");
    }
    return nullptr;
  } catch (const std::exception&) {
    // OpenCV's YAML parser throws std::length_error for some malformed documents.
    sink.error("syntax error: cannot parse the document");
    return nullptr;
  }
  if (!fs->isOpened()) {
    sink.error("not a YAML, XML or JSON FileStorage document");
    return nullptr;
  }
  if (!fs->root().isMap()) {
    sink.error("the top level is " + describe(fs->root()) + ", expected a map of named fields");
    return nullptr;
  }
  return fs;
}

void report_unexpected_exception(const std::exception& e, DiagnosticSink& sink) {
  const auto* cv_error = dynamic_cast<const cv::Exception*>(&e);
  sink.error("malformed content (" + (cv_error ? cv_error->err : std::string(e.what())) + ")");
}

bool has_field(const cv::FileNode& map, const std::string& key) { return !map[key].isNone(); }

std::optional<int> read_positive_int(const cv::FileNode& map, const std::string& key, DiagnosticSink& sink) {
  const cv::FileNode n = map[key];
  if (n.isNone()) {
    sink.error(key + " is missing");
    return std::nullopt;
  }
  const double value = is_number(n) ? static_cast<double>(n) : 0.0;
  if (!is_number(n) || !(value >= 1.0 && value <= 1e6) || std::floor(value) != value) {
    sink.error(key + " is " + describe(n) + ", expected a positive whole number");
    return std::nullopt;
  }
  return static_cast<int>(value);
}

std::optional<std::string> read_text(const cv::FileNode& map, const std::string& key, DiagnosticSink& sink) {
  const cv::FileNode n = map[key];
  if (n.isNone()) {
    sink.error(key + " is missing");
    return std::nullopt;
  }
  if (!n.isString()) {
    sink.error(key + " is " + describe(n) + ", expected text");
    return std::nullopt;
  }
  return static_cast<std::string>(n);
}

std::optional<Eigen::MatrixXd> read_matrix(const cv::FileNode& map, const std::string& key, int rows, int cols,
                                           DiagnosticSink& sink) {
  const auto data = read_matrix_data(map, key, sink);
  if (!data) return std::nullopt;
  if (data->rows >= 0 && (data->rows != rows || data->cols != cols)) {
    sink.error(key + " is " + std::to_string(data->rows) + "x" + std::to_string(data->cols) + ", expected " +
               std::to_string(rows) + "x" + std::to_string(cols));
    return std::nullopt;
  }
  const auto expected = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (data->values.size() != expected) {
    sink.error(key + " has " + std::to_string(data->values.size()) + " values, expected " + std::to_string(expected));
    return std::nullopt;
  }
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = data->values[static_cast<std::size_t>(r * cols + c)];
  return m;
}

std::optional<std::vector<double>> read_coefficients(const cv::FileNode& map, const std::string& key,
                                                     DiagnosticSink& sink) {
  auto data = read_matrix_data(map, key, sink);
  if (!data) return std::nullopt;
  if (data->rows >= 0) {
    const auto declared = static_cast<std::size_t>(data->rows) * static_cast<std::size_t>(data->cols);
    if (data->values.size() != declared) {
      sink.error(key + " has " + std::to_string(data->values.size()) + " values, expected " + std::to_string(declared) +
                 " (" + std::to_string(data->rows) + "x" + std::to_string(data->cols) + ")");
      return std::nullopt;
    }
  }
  return std::move(data->values);
}

}  // namespace agarre::vision
