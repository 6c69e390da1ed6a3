// cgal_harmonic_points: CGAL 5.5's Harmonic_coordinates_2 as a whole process, the reference
// that `morphox coords --method harmonic` is timed against (tools/bench/process_figures.py):
//   cgal_harmonic_points CAGE_FILE POINTS_FILE MAX_EDGE [SEED_X SEED_Y]
// Files as for `morphox coords`: one "x y" per line. Meshes the cage with
// Delaunay_domain_2::create(MAX_EDGE, seed) (seed: a point inside, default the vertex average),
// solves, and prints one line of coordinates per point ("%.17g", space separated).

#include <CGAL/Barycentric_coordinates_2/Delaunay_domain_2.h>
#include <CGAL/Barycentric_coordinates_2/Harmonic_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Domain = CGAL::Barycentric_coordinates::Delaunay_domain_2<std::vector<Point>, Kernel>;
using Harmonic =
    CGAL::Barycentric_coordinates::Harmonic_coordinates_2<std::vector<Point>, Domain, Kernel>;

bool read_points(const char* path, std::vector<Point>& out) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cgal_harmonic_points: cannot open '%s'\n", path);
    return false;
  }
  for (double x, y; in >> x >> y;) out.emplace_back(x, y);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: cgal_harmonic_points CAGE_FILE POINTS_FILE MAX_EDGE [X Y]\n");
    return 2;
  }
  std::vector<Point> cage, points;
  if (!read_points(argv[1], cage) || !read_points(argv[2], points)) return 2;
  if (cage.size() < 3) {
    std::fprintf(stderr, "cgal_harmonic_points: the cage needs at least 3 vertices\n");
    return 2;
  }
  double sx = 0, sy = 0;
  for (const Point& v : cage) sx += v.x(), sy += v.y();
  Point seed(sx / double(cage.size()), sy / double(cage.size()));
  if (argc == 6) seed = Point(std::atof(argv[4]), std::atof(argv[5]));

  Domain domain(cage);
  domain.create(std::atof(argv[3]), std::vector<Point>{seed});
  Harmonic harmonic(cage, domain);
  harmonic.compute();
  std::vector<double> values;
  std::string line;
  for (const Point& p : points) {
    values.clear();
    harmonic(p, std::back_inserter(values));
    line.clear();
    char number[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::snprintf(number, sizeof number, i ? " %.17g" : "%.17g", values[i]);
      line += number;
    }
    std::puts(line.c_str());
  }
  return 0;
}
