#include "plan/thesis_grid_planner.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "maps/compass.h"

namespace garcia::plan {

namespace {

constexpr double kEighth = std::numbers::pi / 4;  // 45 degrees, the listing's rotAngle45

// Heading in eighths of a turn counter-clockwise from North, wrapped into (-4, 4].
int wrap_eighths(int k) {
  k %= 8;
  if (k <= -4) k += 8;
  if (k > 4) k -= 8;
  return k;
}

// Builds the plan while tracking the heading (in eighths from North) and the net rotation.
class Builder {
 public:
  Builder(const PlanRequest& r, Plan* out)
      : r_(r), out_(out), row_(r.start.row), col_(r.start.col) {
    out_->cells.push_back(r.start);
  }
  void pivot(int eighths) {
    if (eighths == 0) return;
    out_->steps.push_back({BehaviorKind::kPivot, eighths * kEighth});
    heading_ += eighths;
    turned_ += eighths;
  }
  // Turn to face `heading` (eighths from North) the shorter way (+4 when it is a half turn).
  void face(int heading) { pivot(wrap_eighths(heading - heading_)); }
  void diagonal_step(int drow, int dcol) {
    out_->steps.push_back({BehaviorKind::kMove, std::sqrt(2.0) * r_.grid.square});
    row_ += drow;
    col_ += dcol;
    out_->cells.push_back({row_, col_});
  }
  void straight(int drow, int dcol, int squares) {
    out_->steps.push_back({BehaviorKind::kMove, squares * r_.grid.square});
    for (int i = 0; i < squares; ++i) {
      row_ += drow;
      col_ += dcol;
      out_->cells.push_back({row_, col_});
    }
  }
  // Undo the net rotation since the robot last faced North; a half turn is unwound the way it
  // was made (the listing's pivot(pi) ... pivot(-pi)).
  void back_to_north() {
    int k = wrap_eighths(-turned_);
    if (k == 4 && turned_ > 0) k = -4;
    pivot(k);
  }
  void set_heading(int eighths) { heading_ = eighths; }  // the facing before any pivot
  void reset_turned() { turned_ = 0; }
  int row() const { return row_; }
  int col() const { return col_; }
  int heading() const { return heading_; }

 private:
  const PlanRequest& r_;
  Plan* out_;
  int row_, col_;
  int heading_ = 0;  // eighths CCW from North
  int turned_ = 0;   // net eighths turned since facing North
};

// Straight leg to the target once row or column is shared: the listing's "same row" and
// "same col" blocks. Headings in eighths from North: W = +2, E = -2, S = 4.
void straight_leg(Builder& b, const Cell& t) {
  if (b.row() == t.row) {
    int n = t.col - b.col();
    if (n == 0) return;
    b.face(n > 0 ? -2 : 2);
    b.straight(0, n > 0 ? 1 : -1, std::abs(n));
  } else {
    int n = t.row - b.row();
    b.face(n > 0 ? 4 : 0);
    b.straight(n > 0 ? 1 : -1, 0, std::abs(n));
  }
}

}  // namespace

Plan ThesisGridPlanner::plan(const PlanRequest& r) const {
  validate_request(r);
  Plan out;
  Builder b(r, &out);
  // Our addition: face North first when the host said otherwise (the listing assumes North);
  // without the final pivot, start from that facing instead.
  if (r.facing != maps::Dir::kUnknown && r.facing != maps::Dir::kN) {
    double yaw_from_north = maps::wrap_angle(maps::dir_to_yaw(r.facing) - std::numbers::pi / 2);
    int k = static_cast<int>(std::lround(yaw_from_north / kEighth));
    b.set_heading(k);
    if (final_pivot_) {
      b.face(0);
      b.reset_turned();
    }
  }
  const Cell& t = r.target;
  const int drow = t.row - r.start.row;
  const int dcol = t.col - r.start.col;
  if (drow != 0 && dcol != 0 && !final_pivot_) {
    // From the robot's facing straight onto the diagonal: SW +3, SE -3, NW +1, NE -1.
    b.face(drow > 0 ? (dcol < 0 ? 3 : -3) : (dcol < 0 ? 1 : -1));
    const int sr = drow > 0 ? 1 : -1;
    const int sc = dcol > 0 ? 1 : -1;
    while (b.row() != t.row && b.col() != t.col) b.diagonal_step(sr, sc);
  } else if (drow != 0 && dcol != 0) {
    // Diagonal part. South: the listing turns around (pi) and then +-45; North: +-45 at once.
    if (drow > 0) {
      b.pivot(4);
      b.pivot(dcol < 0 ? -1 : 1);  // facing SW or SE
    } else {
      b.pivot(dcol < 0 ? 1 : -1);  // facing NW or NE
    }
    const int sr = drow > 0 ? 1 : -1;
    const int sc = dcol > 0 ? 1 : -1;
    while (b.row() != t.row && b.col() != t.col) b.diagonal_step(sr, sc);
  }
  straight_leg(b, t);
  if (final_pivot_) b.back_to_north();
  out.end_yaw = maps::wrap_angle(std::numbers::pi / 2 + b.heading() * kEighth);
  return out;
}

}  // namespace garcia::plan
