#include "dem/steadiness.h"

#include <cmath>
#include <sstream>

namespace nlgran::dem {

std::map<std::string, SeriesTrend> series_trends(const std::map<std::string, std::vector<double>>& series,
                                                 const std::vector<std::string>& names, int blocks) {
  std::map<std::string, SeriesTrend> out;
  const auto time = series.find("t");
  if (time == series.end() || blocks < 3) return out;
  const std::vector<double>& t = time->second;
  const std::size_t n = t.size(), per = n / std::size_t(blocks);
  if (per < 2) return out;
  for (const auto& name : names) {
    const auto it = series.find(name);
    if (it == series.end() || it->second.size() != n) continue;
    const std::vector<double>& v = it->second;
    const std::size_t nb = std::size_t(blocks);
    std::vector<double> bt(nb), bv(nb);
    for (int b = 0; b < blocks; ++b) {
      double st = 0, sv = 0;
      for (std::size_t k = std::size_t(b) * per; k < std::size_t(b + 1) * per; ++k) st += t[k], sv += v[k];
      bt[std::size_t(b)] = st / double(per), bv[std::size_t(b)] = sv / double(per);
    }
    double mt = 0, mv = 0;
    for (int b = 0; b < blocks; ++b) mt += bt[std::size_t(b)], mv += bv[std::size_t(b)];
    mt /= blocks, mv /= blocks;
    double stt = 0, stv = 0;
    for (int b = 0; b < blocks; ++b) {
      stt += (bt[std::size_t(b)] - mt) * (bt[std::size_t(b)] - mt);
      stv += (bt[std::size_t(b)] - mt) * (bv[std::size_t(b)] - mv);
    }
    if (!(stt > 0)) continue;
    const double slope = stv / stt;
    double rss = 0;
    for (int b = 0; b < blocks; ++b) {
      const double r = bv[std::size_t(b)] - mv - slope * (bt[std::size_t(b)] - mt);
      rss += r * r;
    }
    const double slope_err = std::sqrt(rss / double(blocks - 2) / stt);
    const double span = t.back() - t.front();
    SeriesTrend tr;
    tr.mean = mv;
    tr.change = slope * span;
    tr.change_err = slope_err * span;
    tr.steady = tr.within_errors();
    out[name] = tr;
  }
  return out;
}

bool steady(const std::map<std::string, SeriesTrend>& trends) {
  for (const auto& [name, tr] : trends)
    if (!tr.steady) return false;
  return true;
}

void add_steadiness_warnings(const std::map<std::string, SeriesTrend>& trends, std::vector<std::string>& warnings) {
  for (const auto& [name, tr] : trends) {
    if (tr.steady) continue;
    std::ostringstream o;
    o.precision(3);
    o << "not steady: " << name << " changed by " << tr.change << " +- " << tr.change_err << " over the measurement (mean "
      << tr.mean << ")";
    warnings.push_back(o.str());
  }
}

}  // namespace nlgran::dem
