#include "plan/reservation_table.h"

#include <algorithm>

namespace garcia::plan {

ReservationTable::ReservationTable(int cells, int margin_slots)
    : margin_(std::max(0, margin_slots)), taken_(static_cast<size_t>(std::max(0, cells))) {}

void ReservationTable::reserve(int cell, int begin, int end) {
  if (cell < 0 || cell >= static_cast<int>(taken_.size()) || end <= begin) return;
  taken_[static_cast<size_t>(cell)].emplace_back(begin - margin_, end + margin_);
  last_end_ = std::max(last_end_, end + margin_);
}

void ReservationTable::hold(int cell, int from) {
  if (cell < 0 || cell >= static_cast<int>(taken_.size())) return;
  taken_[static_cast<size_t>(cell)].emplace_back(from - margin_, kForever);
}

bool ReservationTable::free(int cell, int begin, int end) const {
  if (cell < 0 || cell >= static_cast<int>(taken_.size())) return false;
  for (const auto& [b, e] : taken_[static_cast<size_t>(cell)]) {
    if (b < end && begin < e) return false;
  }
  return true;
}

bool ReservationTable::free_from(int cell, int from) const {
  return free(cell, from, kForever);
}

bool ReservationTable::held(int cell) const {
  if (cell < 0 || cell >= static_cast<int>(taken_.size())) return false;
  for (const auto& r : taken_[static_cast<size_t>(cell)]) {
    if (r.second == kForever) return true;
  }
  return false;
}

int ReservationTable::free_after(int cell) const {
  if (cell < 0 || cell >= static_cast<int>(taken_.size())) return kForever;
  int after = 0;
  for (const auto& r : taken_[static_cast<size_t>(cell)]) after = std::max(after, r.second);
  return after;
}

}  // namespace garcia::plan
