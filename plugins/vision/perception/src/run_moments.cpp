// Written by hand: OpenCV has no moments from contours that count pixels (cv::moments of a
// contour integrates the polygon through the pixel centres, which leaves out half of every
// boundary pixel), and cv::moments of a mask costs a pass over the object's bounding box
// plus drawing the mask: about 20 times the cost of this O(perimeter) sum on a 250x190
// object, which alone would exceed the primary perception's time budget.
#include "run_moments.hpp"

#include <array>

namespace agarre::vision::detail {

namespace {

// Freeman directions with v down: 0 E, 1 SE, 2 S, 3 SW, 4 W, 5 NW, 6 N, 7 NE. Going up the
// codes turns clockwise on the screen.
constexpr int east = 0;
constexpr int west = 4;

int direction(const cv::Point& from, const cv::Point& to) {
  static constexpr std::array<int, 9> code = {5, 6, 7, 4, -1, 0, 3, 2, 1};  // [(dv+1)*3 + (du+1)]
  return code[static_cast<std::size_t>((to.y - from.y + 1) * 3 + (to.x - from.x + 1))];
}

// Sum of x^p for x = 0 .. n (valid for negative n too: F_p(n) - F_p(n-1) = n^p).
double f0(double n) { return n + 1.0; }
double f1(double n) { return n * (n + 1.0) / 2.0; }
double f2(double n) { return n * (n + 1.0) * (2.0 * n + 1.0) / 6.0; }

// A run [a, b] on row v adds F(b) - F(a - 1): its end adds F(b), its start subtracts F(a - 1).
void add_terms(double u, double v, double sign, RawMoments& s) {
  const double count = sign * f0(u);
  const double first = sign * f1(u);
  s.m00 += count;
  s.m10 += first;
  s.m20 += sign * f2(u);
  s.m01 += v * count;
  s.m11 += v * first;
  s.m02 += v * v * count;
}
void add_end(const cv::Point& p, RawMoments& s) { add_terms(p.x, p.y, 1.0, s); }
void add_start(const cv::Point& p, RawMoments& s) { add_terms(p.x - 1.0, p.y, -1.0, s); }

}  // namespace

void add_run_ends(std::span<const cv::Point> contour, bool internal, cv::Point origin, RawMoments& sums) {
  const std::size_t n = contour.size();
  if (n == 0) return;
  if (n == 1) {  // a lone pixel: the run starts and ends here
    const cv::Point p = contour[0] - origin;
    add_start(p, sums);
    add_end(p, sums);
    return;
  }
  // Around each visit of a pixel, the neighbours between the direction it came from and the
  // one it goes to, turning towards the background, are background (border following scans
  // exactly those before finding the next pixel). The background is on the left of a
  // clockwise external contour (turn clockwise from "back" to "next") and on the right of a
  // clockwise hole (turn counter-clockwise). Every background 4-neighbour of the object is
  // swept exactly once by the contour of its region: a swept west neighbour starts a run, a
  // swept east neighbour ends one.
  const int turn = internal ? 7 : 1;  // +1 or -1 modulo 8
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point& here = contour[i];
    const int back = direction(here, contour[(i + n - 1) % n]);
    const int next = direction(here, contour[(i + 1) % n]);
    if (back < 0 || next < 0) continue;  // a repeated point: findContours never gives one
    bool starts = false;
    bool ends = false;
    for (int k = (back + turn) % 8; k != next; k = (k + turn) % 8) {
      starts = starts || k == west;
      ends = ends || k == east;
    }
    if (starts || ends) {
      const cv::Point p = here - origin;
      if (starts) add_start(p, sums);
      if (ends) add_end(p, sums);
    }
  }
}

}  // namespace agarre::vision::detail
