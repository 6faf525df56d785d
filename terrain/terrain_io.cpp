// terrain_io.cpp: terrain CSV writing (fixed precision, locale-independent) and strict reading.
#include "terrain_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <vector>
#include <string>
#include <fstream>
#include <sstream>

#include "generator.h"
#include "geometry.h"
#include "params.h"
#include "util/units.h"

namespace hop {

namespace {

const std::vector<std::string> kSegmentColumns = {"x0",   "y0",          "x1",        "y1",     "mu_s",
                                                  "mu_k", "restitution", "stiffness", "damping"};
const std::vector<std::string> kObstacleColumns = {"x",    "width",       "height",    "vx",      "travel",
                                                   "mu_s", "mu_k",        "restitution", "stiffness", "damping"};

// --- writing ------------------------------------------------------------------------------------

/// v with `decimals` decimals ("%.*f"); a rounded negative zero ("-0.000000") loses its sign. A
/// value those decimals do not hold exactly (a user's 1e-7 m segment) is written in the shortest
/// form that reads back as the same double ("1e-07"), so a written file always reads back as the
/// terrain it was written from.
void put_fixed(std::string& line, double v, int decimals) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string text(buf);
  double back = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), back);
  if (r.ec != std::errc() || back != v) {
    auto s = std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, s.ptr);
    return;
  }
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  line += text;
}

/// One row: the numbers at 6 decimals, then the material columns, then '\n'.
void put_row(std::string& line, std::initializer_list<double> numbers, const Material& m) {
  for (double v : numbers) {
    put_fixed(line, v, 6);
    line += ',';
  }
  // friction and restitution at 6 decimals, stiffness and damping at 1
  put_fixed(line, m.mu_s, 6);
  line += ',';
  put_fixed(line, m.mu_k, 6);
  line += ',';
  put_fixed(line, m.restitution, 6);
  line += ',';
  put_fixed(line, m.stiffness, 1);
  line += ',';
  put_fixed(line, m.damping, 1);
  line += '\n';
}

std::string join(const std::vector<std::string>& cols) {
  std::string s;
  for (std::size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + cols[i];
  return s;
}

// --- reading ------------------------------------------------------------------------------------

/// One data row of a terrain CSV file and the line it was on.
// the cells of one CSV line, blanks around each trimmed (the terrain files and terrains.csv need no
// quoting: their writers refuse such names)
std::vector<std::string> split_fields(const std::string& row) {
  std::vector<std::string> f;
  std::size_t start = 0;
  while (true) {
    std::size_t c = row.find(',', start);
    std::string s = row.substr(start, c == std::string::npos ? std::string::npos : c - start);
    std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    f.push_back(a == std::string::npos ? std::string() : s.substr(a, b - a + 1));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return f;
}

struct CsvRow {
  int line = 0;
  std::vector<double> v;
};

/// Reads one CSV file of numbers with a fixed header; every error names file, line and column.
class CsvReader {
 public:
  CsvReader(const std::string& path, const std::vector<std::string>& columns) : path_(path), cols_(columns) {}

  /// All data rows; each has exactly cols_.size() finite numbers.
  std::vector<CsvRow> read() {
    std::vector<std::string> rows = split_lines(read_bounded());
    if (rows.empty() || (rows.size() == 1 && rows[0].empty()))
      fail(1, "", "empty file (expected the header '" + join(cols_) + "')");
    check_header(rows[0]);
    std::vector<CsvRow> out;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      int line = static_cast<int>(i) + 1;
      if (rows[i].empty()) {
        if (i + 1 == rows.size()) break;  // final newline
        fail(line, "", "empty line");
      }
      out.push_back({line, parse_row(rows[i], line)});
    }
    return out;
  }

  [[noreturn]] void fail(int line, const std::string& column, const std::string& what) const {
    std::string msg = path_ + ":" + std::to_string(line) + ": ";
    if (!column.empty()) msg += "column '" + column + "': ";
    throw TerrainFileError(msg + what);
  }

 private:
  /// The whole file: a regular file of at most kMaxTerrainFileBytes (never a directory, a device
  /// such as /dev/zero, a fifo or a socket: O_NONBLOCK so that opening a fifo does not wait).
  std::string read_bounded() const {
    int fd = open(path_.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw TerrainFileError(path_ + ": cannot open file (" + std::strerror(errno) + ")");
    struct stat st {};
    std::string what;
    if (fstat(fd, &st) != 0)
      what = std::string("cannot read file (") + std::strerror(errno) + ")";
    else if (!S_ISREG(st.st_mode))
      what = std::string("not a regular file (") + (S_ISDIR(st.st_mode) ? "a directory" : "a device, fifo or socket") +
             "): a terrain file must be a CSV file";
    else if (static_cast<std::uint64_t>(st.st_size) > kMaxTerrainFileBytes)
      what = "file of " + std::to_string(st.st_size) + " bytes: a terrain file may have at most " +
             std::to_string(kMaxTerrainFileBytes) + " bytes (64 MiB)";
    std::string text;
    if (what.empty()) {
      text.resize(static_cast<std::size_t>(st.st_size));
      std::size_t got = 0;
      // read one byte more than the size said, to see a file that grows meanwhile
      char extra;
      while (what.empty()) {
        char* dst = got < text.size() ? &text[got] : &extra;
        std::size_t want = got < text.size() ? text.size() - got : 1;
        ssize_t n = ::read(fd, dst, want);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) what = std::string("cannot read file (") + std::strerror(errno) + ")";
        else if (n == 0) break;
        else if (got >= text.size()) what = "file grew while it was read";
        else got += static_cast<std::size_t>(n);
      }
      text.resize(got);
    }
    close(fd);
    if (!what.empty()) throw TerrainFileError(path_ + ": " + what);
    return text;
  }

  static std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> rows;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t nl = text.find('\n', start);
      std::string row = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      if (!row.empty() && row.back() == '\r') row.pop_back();
      rows.push_back(row);
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
    if (rows.size() > 1 && rows.back().empty()) rows.pop_back();
    return rows;
  }



  void check_header(const std::string& row) const {
    std::vector<std::string> f = split_fields(row);
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      if (i >= f.size()) fail(1, cols_[i], "missing column (expected the header '" + join(cols_) + "')");
      if (f[i] != cols_[i])
        fail(1, cols_[i], "header has '" + f[i] + "' where '" + cols_[i] + "' is expected (header '" +
                              join(cols_) + "')");
    }
    if (f.size() > cols_.size()) fail(1, f[cols_.size()], "unexpected extra column");
  }

  std::vector<double> parse_row(const std::string& row, int line) const {
    std::vector<std::string> f = split_fields(row);
    if (f.size() < cols_.size())
      fail(line, cols_[f.size()], "missing value (" + std::to_string(f.size()) + " of " +
                                     std::to_string(cols_.size()) + " columns)");
    if (f.size() > cols_.size())
      fail(line, "", "extra value '" + f[cols_.size()] + "' after column '" + cols_.back() + "'");
    std::vector<double> v(cols_.size());
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      const std::string& s = f[i];
      double x = 0;
      auto r = std::from_chars(s.data(), s.data() + s.size(), x);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
        fail(line, cols_[i], "'" + s + "' is not a number");
      if (!std::isfinite(x)) fail(line, cols_[i], "'" + s + "' is not a finite number");
      v[i] = x;
    }
    return v;
  }

  std::string path_;
  std::vector<std::string> cols_;
};

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Material columns start at `c0`; checks ranges (docs/terrain.md, file formats) and mu_k <= mu_s.
Material read_material(const CsvReader& r, const std::vector<double>& v, std::size_t c0, int line,
                       const std::vector<std::string>& cols) {
  Material m{v[c0], v[c0 + 1], v[c0 + 2], v[c0 + 3], v[c0 + 4]};
  auto range = [&](std::size_t c, double x, double lo, double hi, bool open_lo) {
    if (x < lo || x > hi || (open_lo && x == lo))
      r.fail(line, cols[c], num(x) + " is out of range " + (open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]");
  };
  // the bounds of the [terrain] material keys (terrain/params.h)
  range(c0, m.mu_s, 0, kMaterialMuMax, false);
  range(c0 + 1, m.mu_k, 0, kMaterialMuMax, false);
  if (m.mu_k > m.mu_s) r.fail(line, cols[c0 + 1], num(m.mu_k) + " is greater than mu_s " + num(m.mu_s));
  range(c0 + 2, m.restitution, 0, kMaterialRestitutionMax, false);
  range(c0 + 3, m.stiffness, kMaterialStiffnessMin, kMaterialStiffnessMax, false);
  range(c0 + 4, m.damping, 0, kMaterialDampingMax, false);
  return m;
}

/// Reads the segment file into t.segments: numbers, ranges, monotone, contiguous.
void read_segments(const std::string& path, Terrain& t) {
  CsvReader reader(path, kSegmentColumns);
  const std::vector<CsvRow> rows = reader.read();
  if (rows.empty()) reader.fail(2, "", "no segments after the header");
  for (const auto& [line, v] : rows) {
    for (std::size_t c = 0; c < 4; ++c)
      if (std::fabs(v[c]) > 1e6) reader.fail(line, kSegmentColumns[c], num(v[c]) + " is out of range [-1e6, 1e6]");
    Segment s;
    s.x0 = v[0], s.y0 = v[1], s.x1 = v[2], s.y1 = v[3];
    if (!(s.x1 > s.x0)) reader.fail(line, "x1", num(s.x1) + " is not greater than x0 " + num(s.x0));
    if (!t.segments.empty()) {
      const Segment& p = t.segments.back();
      if (s.x0 != p.x1)
        reader.fail(line, "x0", num(s.x0) + " does not continue the previous segment's x1 " + num(p.x1));
      if (s.y0 != p.y1)
        reader.fail(line, "y0", num(s.y0) + " does not continue the previous segment's y1 " + num(p.y1));
    }
    s.material = read_material(reader, v, 4, line, kSegmentColumns);
    t.segments.push_back(s);
  }
}

/// Reads an obstacle file into t.obstacles: ranges, swept footprints inside the profile and apart.
void read_obstacles(const std::string& path, Terrain& t) {
  CsvReader reader(path, kObstacleColumns);
  double prev_hi = t.x_min();
  for (const auto& [line, v] : reader.read()) {
    Obstacle o;
    o.x = v[0], o.width = v[1], o.height = v[2], o.vx = v[3], o.travel = v[4];
    if (!(o.width > 0 && o.width <= 100)) reader.fail(line, "width", num(o.width) + " is out of range (0, 100]");
    if (!(o.height > 0 && o.height <= 10)) reader.fail(line, "height", num(o.height) + " is out of range (0, 10]");
    if (std::fabs(o.vx) > 100) reader.fail(line, "vx", num(o.vx) + " is out of range [-100, 100]");
    if (o.travel < 0 || o.travel > 1e4) reader.fail(line, "travel", num(o.travel) + " is out of range [0, 10000]");
    double lo = o.x - 0.5 * o.width - o.travel, hi = o.x + 0.5 * o.width + o.travel;
    if (lo < t.x_min() || hi > t.x_max())
      reader.fail(line, "x", num(o.x) + ": the obstacle's swept footprint [" + num(lo) + ", " + num(hi) +
                                 "] is outside the profile [" + num(t.x_min()) + ", " + num(t.x_max()) + "]");
    if (!t.obstacles.empty() && lo < prev_hi)
      reader.fail(line, "x", num(o.x) + ": the obstacle's swept footprint overlaps the previous obstacle's");
    prev_hi = hi;
    o.material = read_material(reader, v, 5, line, kObstacleColumns);
    t.obstacles.push_back(o);
  }
}

}  // namespace

// --- public -------------------------------------------------------------------------------------

void write_segments_csv(const Terrain& t, std::ostream& out) {
  std::string s = join(kSegmentColumns) + "\n";
  for (const Segment& g : t.segments) put_row(s, {g.x0, g.y0, g.x1, g.y1}, g.material);
  out << s;
}

void write_obstacles_csv(const Terrain& t, std::ostream& out) {
  std::string s = join(kObstacleColumns) + "\n";
  for (const Obstacle& o : t.obstacles) put_row(s, {o.x, o.width, o.height, o.vx, o.travel}, o.material);
  out << s;
}

std::string obstacles_path_for(const std::string& segments_path) {
  std::string base = segments_path;
  if (base.size() >= 4 && base.compare(base.size() - 4, 4, ".csv") == 0) base.resize(base.size() - 4);
  return base + ".obstacles.csv";
}

namespace {

// A terrain file a batch wrote, DIR/terrains/TNNNN.csv beside DIR/terrains.csv, keeps the class and
// difficulty of terrain NNNN there, so that a re-imported set can be fitted for boundaries as the
// batch was. Any other file stays class "file" with no difficulty.
void adopt_batch_labels(const std::string& path, Terrain& t) {
  const std::size_t slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  int number = -1;
  if (name.size() < 6 || name[0] != 'T' || name.compare(name.size() - 4, 4, ".csv") != 0) return;
  const std::string digits = name.substr(1, name.size() - 5);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return;
  if (std::from_chars(digits.data(), digits.data() + digits.size(), number).ec != std::errc{}) return;
  const std::size_t up = folder.rfind('/');
  if ((up == std::string::npos ? folder : folder.substr(up + 1)) != "terrains") return;
  const std::string table = (up == std::string::npos ? std::string(".") : folder.substr(0, up)) + "/terrains.csv";
  struct stat st {};  // only a regular file: a fifo there would block the read
  if (stat(table.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::uint64_t>(st.st_size) > kMaxTerrainFileBytes)
    return;
  std::ifstream in(table, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line)) return;
  const std::vector<std::string> head = split_fields(line);
  auto column = [&head](const char* n) { return std::find(head.begin(), head.end(), n) - head.begin(); };
  const std::size_t c_terrain = column("terrain"), c_class = column("terrain_class"), c_d = column("difficulty");
  if (c_terrain >= head.size() || c_class >= head.size()) return;
  for (long n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> cells = split_fields(line);
    if (cells.size() != head.size() || cells[c_terrain] != std::to_string(number)) continue;
    const std::string where = table + ":" + std::to_string(n) + ": terrain " + std::to_string(number) + ": ";
    if (cells[c_class].empty() || cells[c_class].find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos)
      throw TerrainFileError(where + "terrain_class '" + cells[c_class] + "' is not a class name");
    t.terrain_class = cells[c_class];
    if (c_d < head.size() && !cells[c_d].empty()) {
      double d = NAN;
      const auto r = std::from_chars(cells[c_d].data(), cells[c_d].data() + cells[c_d].size(), d);
      if (r.ec != std::errc{} || r.ptr != cells[c_d].data() + cells[c_d].size() || !(d >= 0 && d <= 1))
        throw TerrainFileError(where + "difficulty '" + cells[c_d] + "' is not a number in [0, 1]");
      t.difficulty = d;
    }
    return;
  }
}

}  // namespace

Terrain read_terrain_file(const std::string& path, int index) {
  Terrain t;
  t.index = index;
  t.terrain_class = "file";
  t.seed = 0;
  read_segments(path, t);
  adopt_batch_labels(path, t);
  // obstacles, when the companion file exists
  // (anything at that name: a directory or a dangling link there is refused, not overlooked)
  const std::string opath = obstacles_path_for(path);
  struct stat st {};
  if (lstat(opath.c_str(), &st) == 0) read_obstacles(opath, t);

  // exact check (CGAL) of what the row checks cannot see
  try {
    validate_profile_exact(t);
  } catch (const std::invalid_argument& e) {
    throw TerrainFileError(path + ":1: " + e.what());
  }
  t.start_x = default_start_x(t);
  return t;
}

std::string terrains_csv_header() {
  return "terrain,terrain_class,seed,length_m,mean_slope_deg,max_slope_deg,roughness_m,mu_s_min,mu_s_max,"
         "restitution_max,obstacles,difficulty,source\n";
}

std::string terrain_source_cell(const std::string& path) {
  std::string name = path;  // the path as the batch was given it: T0000.csv of two batches stay apart
  for (char& ch : name) {
    if (ch == ',') ch = ';';
    else if (ch == '"') ch = '\'';
    else if (static_cast<unsigned char>(ch) < 0x20) ch = ' ';
  }
  return name;
}

std::string terrains_csv_without_source(const std::string& line) {
  const std::size_t comma = line.rfind(',');
  if (comma == std::string::npos) return line;
  const bool newline = !line.empty() && line.back() == '\n';
  return line.substr(0, comma) + (newline ? "\n" : "");
}

TerrainStats terrain_stats(const Terrain& t) {
  TerrainStats st;
  st.length_m = t.length();
  st.obstacles = static_cast<int>(t.obstacles.size());
  if (t.segments.empty()) return st;
  st.mu_s_min = st.mu_s_max = t.segments.front().material.mu_s;
  double weighted = 0;
  for (const Segment& s : t.segments) {
    double dx = s.x1 - s.x0;
    double deg = deg_from_rad(std::fabs(std::atan2(s.y1 - s.y0, dx)));
    weighted += deg * dx;
    st.max_slope_deg = std::max(st.max_slope_deg, deg);
    st.mu_s_min = std::min(st.mu_s_min, s.material.mu_s);
    st.mu_s_max = std::max(st.mu_s_max, s.material.mu_s);
    st.restitution_max = std::max(st.restitution_max, s.material.restitution);
  }
  st.mean_slope_deg = st.length_m > 0 ? weighted / st.length_m : 0;

  // roughness: RMS of y minus its moving average over +-1 m (window clipped to the profile)
  const double h = 0.05, half = 1.0;
  int n = static_cast<int>(std::floor(st.length_m / h)) + 1;
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = ground_height_at(t, t.x_min() + i * h);
  std::vector<double> prefix(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) prefix[i + 1] = prefix[i] + y[i];
  int w = static_cast<int>(std::lround(half / h));
  double sum2 = 0;
  for (int i = 0; i < n; ++i) {
    int a = std::max(0, i - w), b = std::min(n - 1, i + w);
    double mean = (prefix[static_cast<std::size_t>(b) + 1] - prefix[static_cast<std::size_t>(a)]) / (b - a + 1);
    double d = y[static_cast<std::size_t>(i)] - mean;
    sum2 += d * d;
  }
  st.roughness_m = std::sqrt(sum2 / n);
  return st;
}

std::string terrains_csv_row(const Terrain& t, const std::string& source) {
  TerrainStats st = terrain_stats(t);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d,%s,%llu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,", t.index,
                t.terrain_class.c_str(), static_cast<unsigned long long>(t.seed), st.length_m, st.mean_slope_deg,
                st.max_slope_deg, st.roughness_m, st.mu_s_min, st.mu_s_max, st.restitution_max, st.obstacles);
  std::string row = buf;
  if (std::isfinite(t.difficulty)) {  // empty when the terrain is not levelled
    std::snprintf(buf, sizeof buf, "%.4f", t.difficulty);
    row += buf;
  }
  return row + "," + terrain_source_cell(source) + "\n";
}

std::string terrain_file_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "T%04d.csv", index);
  return buf;
}

}  // namespace hop
