// Reading the fields of OpenCV FileStorage documents (OpenCV calibration files and ROS
// camera_info YAML) with a message for each missing or malformed field.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "diagnostic_sink.hpp"

namespace agarre::vision {

// Parses YAML, XML or JSON text. YAML without the "%YAML:1.0" directive (ROS writes none) gets
// one, which OpenCV's parser requires. Parse errors are reported with their line; nullptr then,
// or when the top level is not a map of named fields.
std::unique_ptr<cv::FileStorage> open_file_storage(const std::string& text, DiagnosticSink& sink);

// Reports an exception thrown while reading fields (a malformed node the checks missed).
void report_unexpected_exception(const std::exception& e, DiagnosticSink& sink);

bool has_field(const cv::FileNode& map, const std::string& key);

// A positive whole number (image sizes): "image_width is missing", "image_width is 'abc', expected
// a positive whole number".
std::optional<int> read_positive_int(const cv::FileNode& map, const std::string& key, DiagnosticSink& sink);
std::optional<std::string> read_text(const cv::FileNode& map, const std::string& key, DiagnosticSink& sink);
// A rows x cols matrix: a map with rows, cols and data (OpenCV's !!opencv-matrix, ROS's
// {rows, cols, data}) or a flat list of rows * cols numbers, row by row.
std::optional<Eigen::MatrixXd> read_matrix(const cv::FileNode& map, const std::string& key, int rows, int cols,
                                           DiagnosticSink& sink);
// Any number of coefficients (distortion), in the same forms as read_matrix.
std::optional<std::vector<double>> read_coefficients(const cv::FileNode& map, const std::string& key,
                                                     DiagnosticSink& sink);

}  // namespace agarre::vision
