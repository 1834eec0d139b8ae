#include "core/stress_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/h5_file.h"

namespace nlgran {

namespace {
std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

void check(GivenStress& s, const std::string& path) {
  if (s.y.size() < 3) throw InputError(path + ": " + std::to_string(s.y.size()) + " rows; a stress profile needs at least 3");
  for (std::size_t k = 1; k < s.y.size(); ++k)
    if (!(s.y[k] > s.y[k - 1]))
      throw InputError(path + ": y is not strictly increasing at row " + std::to_string(k + 1));
}

GivenStress from_columns(const std::vector<double>& y, const std::vector<double>* sxy, const std::vector<double>* syy,
                         const std::vector<double>* mu, const std::vector<double>* p) {
  GivenStress s;
  s.y = y;
  if (sxy) s.sigma_xy = *sxy, s.sigma_yy = *syy;
  else {
    s.sigma_yy = *p;
    for (std::size_t k = 0; k < y.size(); ++k) s.sigma_xy.push_back((*mu)[k] * (*p)[k]);
  }
  return s;
}
}  // namespace

GivenStress read_stress_file(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError(path + ": cannot read the stress file");
  probe.close();
  GivenStress out;
  if (h5::is_hdf5_file(path)) {
    const h5::Handle f = h5::open_file(path);
    const bool stress = f.has("sigma_xy") && f.has("sigma_yy"), ratio = f.has("mu") && f.has("pressure");
    if (!f.has("y") || (!stress && !ratio))
      throw InputError(path + ": needs the datasets /y and /sigma_xy, /sigma_yy (or /mu, /pressure)");
    std::vector<std::vector<double>> cols;
    const std::vector<std::string> names = stress ? std::vector<std::string>{"y", "sigma_xy", "sigma_yy"}
                                                  : std::vector<std::string>{"y", "mu", "pressure"};
    for (const auto& n : names) {
      cols.push_back(f.read_doubles(n));
      if (cols.back().size() != cols.front().size())
        throw InputError(path + ": dataset /" + n + " has " + std::to_string(cols.back().size()) + " values, /y " +
                         std::to_string(cols.front().size()));
      for (std::size_t k = 0; k < cols.back().size(); ++k) {
        const double v = cols.back()[k];
        if (!std::isfinite(v)) throw InputError(path + ": dataset /" + n + "[" + std::to_string(k) + "] is not finite");
        if ((n == "sigma_yy" || n == "pressure") && !(v > 0))
          throw InputError(path + ": dataset /" + n + "[" + std::to_string(k) + "] = " + std::to_string(v) +
                           " is not > 0 (the normal stress sigma_yy)");
      }
    }
    out = stress ? from_columns(cols[0], &cols[1], &cols[2], nullptr, nullptr)
                 : from_columns(cols[0], nullptr, nullptr, &cols[1], &cols[2]);
    check(out, path);
    return out;
  }
  std::ifstream in(path);
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    header = split(t);
    break;
  }
  const auto index = [&](const char* name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return int(k);
    return -1;
  };
  const int iy = index("y"), ixy = index("sigma_xy"), iyy = index("sigma_yy"), imu = index("mu"), ip = index("pressure");
  const bool stress = ixy >= 0 && iyy >= 0, ratio = imu >= 0 && ip >= 0;
  if (iy < 0 || (!stress && !ratio))
    throw InputError(path + ":" + std::to_string(number) +
                     ": the header must name the columns y,sigma_xy,sigma_yy or y,mu,pressure (CSV)");
  const std::vector<int> use = stress ? std::vector<int>{iy, ixy, iyy} : std::vector<int>{iy, imu, ip};
  std::vector<std::vector<double>> cols(3);
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split(t);
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = std::size_t(use[std::size_t(c)]);
      if (k >= cells.size())
        throw InputError(path + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                         " columns, the header names " + std::to_string(header.size()));
      char* end = nullptr;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path + ":" + std::to_string(number) + ": column " + header[k] + " = '" + cells[k] +
                         "' is not a finite number");
      if (c == 2 && !(v > 0))
        throw InputError(path + ":" + std::to_string(number) + ": column " + header[k] + " = " + cells[k] +
                         " is not > 0 (the normal stress sigma_yy)");
      cols[std::size_t(c)].push_back(v);
    }
  }
  out = stress ? from_columns(cols[0], &cols[1], &cols[2], nullptr, nullptr)
               : from_columns(cols[0], nullptr, nullptr, &cols[1], &cols[2]);
  check(out, path);
  return out;
}

}  // namespace nlgran
