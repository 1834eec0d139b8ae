#include "dem/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nlgran::dem {

void NeighborList::build(const GrainArray<double>& x, const GrainArray<double>& y,
                         const GrainArray<double>& radius, const BoxImages& box, double skin,
                         const std::vector<std::uint32_t>& old_index_of, ThreadTeam* team) {
  const std::size_t n = x.size();
  old_row_start_.swap(row_start);
  old_partner_.swap(partner);
  old_history_.swap(tangential_displacement);
  old_touching_.swap(touching);

  double a_max = 0;
  for (double a : radius) a_max = std::max(a_max, a);
  const double cutoff = 2 * a_max + skin;

  double y_lo = 0, y_hi = box.height;
  if (!box.periodic_y && n > 0) {
    y_lo = *std::min_element(y.begin(), y.end());
    y_hi = *std::max_element(y.begin(), y.end()) + 1e-9;
  }
  const int nx = int(std::floor(box.length / cutoff));
  const int ny = box.periodic_y ? int(std::floor(box.height / cutoff))
                                : std::max(1, int(std::ceil((y_hi - y_lo) / cutoff)));
  if (nx < 3 || (box.periodic_y && ny < 3))
    throw std::invalid_argument("box smaller than three neighbour cells (length " +
                                std::to_string(box.length) + ", height " +
                                std::to_string(box.height) + ", cell " + std::to_string(cutoff) + ")");
  const double cw_x = box.length / nx;
  const double cw_y = box.periodic_y ? box.height / ny : std::max(cutoff, (y_hi - y_lo) / ny);
  auto cell_x = [&](double xv) {
    int c = int(std::floor(xv / cw_x));
    c %= nx;
    return c < 0 ? c + nx : c;
  };
  auto cell_y = [&](double yv) { return std::clamp(int(std::floor((yv - y_lo) / cw_y)), 0, ny - 1); };

  // counting sort of grains into cells
  cell_of_.resize(n);
  cell_start_.assign(std::size_t(nx) * ny + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = std::uint32_t(cell_y(y[i]) * nx + cell_x(x[i]));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
  cell_order_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_order_[fill[cell_of_[i]]++] = std::uint32_t(i);
  }

  row_start.assign(n + 1, 0);
  const int threads = team ? team->threads() : 1;
  auto run_parts = [&](const auto& part) {  // part(t) for every thread t
    if (team) {
      team->run(part);
    } else {
      part(0);
    }
  };
  auto part_begin = [&](int t) { return n * std::size_t(t) / std::size_t(threads); };  // grains [begin(t), begin(t + 1))
  part_partner_.resize(std::size_t(threads));
  auto search = [&](int t) {
    const std::size_t lo = part_begin(t), hi = part_begin(t + 1);
    std::vector<std::uint32_t>& out = part_partner_[std::size_t(t)];
    out.clear();
    out.reserve(std::size_t(4.5 * double(hi - lo)) + 16);
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t row_begin = out.size();
      if (i >= immobile_begin) continue;  // its partners would be later grains, immobile too: none
      const int cy = int(cell_of_[i]) / nx;
      for (int dyc = -1; dyc <= 1; ++dyc) {
        int row = cy + dyc;
        double shift = 0;  // x shift of the image row
        if (row < 0 || row >= ny) {
          if (!box.periodic_y) continue;
          shift = row < 0 ? -box.x_shift_above : box.x_shift_above;
          row = row < 0 ? row + ny : row - ny;
        }
        const int cx = cell_x(x[i] - shift);
        for (int dxc = -1; dxc <= 1; ++dxc) {
          int col = cx + dxc;
          col = col < 0 ? col + nx : col >= nx ? col - nx : col;
          const std::size_t c = std::size_t(row) * nx + col;
          // a cell's grains are in index order (the counting sort keeps it): the half list's
          // partners of i are those after i, and a cell whose last grain is not after i has none
          std::uint32_t k = cell_start_[c];
          const std::uint32_t end = cell_start_[c + 1];
          if (k == end || cell_order_[end - 1] <= i) continue;
          while (cell_order_[k] <= i) ++k;
          for (; k < end; ++k) {
            const std::uint32_t j = cell_order_[k];
            double dx = x[i] - x[j], dy = y[i] - y[j];
            box.minimum_image(dx, dy);
            const double reach = radius[i] + radius[j] + skin;
            if (dx * dx + dy * dy < reach * reach) out.push_back(j);
          }
        }
      }
      std::sort(out.begin() + std::ptrdiff_t(row_begin), out.end());
      row_start[i + 1] = std::uint32_t(out.size() - row_begin);  // row length for now
    }
  };
  run_parts(search);
  for (std::size_t i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
  partner.resize(row_start[n]);
  index_rows();
  {
    std::size_t at = 0;
    for (const auto& part : part_partner_) {
      std::copy(part.begin(), part.end(), partner.begin() + std::ptrdiff_t(at));
      at += part.size();
    }
  }

  // carry the contact history of pairs that stay listed
  tangential_displacement.assign(partner.size(), 0.0);
  touching.assign(partner.size(), 0);
  if (old_row_start_.size() == n + 1 && !old_history_.empty() && old_touching_.size() == old_history_.size()) {
    const bool reordered = !old_index_of.empty();
    auto carry = [&](std::size_t i) {
      for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
        std::uint32_t a = reordered ? old_index_of[i] : std::uint32_t(i);
        std::uint32_t b = reordered ? old_index_of[partner[k]] : partner[k];
        if (a > b) std::swap(a, b);
        const auto first = old_partner_.begin() + old_row_start_[a];
        const auto last = old_partner_.begin() + old_row_start_[a + 1];
        const auto it = std::lower_bound(first, last, b);
        if (it != last && *it == b) {
          tangential_displacement[k] = old_history_[std::size_t(it - old_partner_.begin())];
          touching[k] = old_touching_[std::size_t(it - old_partner_.begin())];
        }
      }
    };
    run_parts([&](int t) {
      for (std::size_t i = part_begin(t), hi = part_begin(t + 1); i < hi; ++i) carry(i);
    });
  }
}

void NeighborList::index_rows() {
  row_of.resize(partner.size());
  for (std::size_t i = 0; i + 1 < row_start.size(); ++i)
    std::fill(row_of.begin() + row_start[i], row_of.begin() + row_start[i + 1], std::uint32_t(i));
}

std::vector<std::size_t> NeighborList::balanced_rows(int parts) const {
  const std::size_t n = row_start.empty() ? 0 : row_start.size() - 1;
  std::vector<std::size_t> bounds(std::size_t(parts) + 1, n);
  bounds[0] = 0;
  std::size_t i = 0;
  for (int t = 1; t < parts; ++t) {
    const std::size_t target = pairs() * std::size_t(t) / std::size_t(parts);
    while (i < n && row_start[i] < target) ++i;
    bounds[std::size_t(t)] = i;
  }
  return bounds;
}

}  // namespace nlgran::dem
