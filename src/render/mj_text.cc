#include "render/mj_text.h"

#include <string>

namespace garcia::render {
namespace {

char printable(char ch) {
  return ch >= 32 && ch <= 126 ? ch : '?';
}

}  // namespace

int MjText::width(std::string_view s) const {
  int w = 0;
  for (char ch : s) w += con_->charWidth[static_cast<unsigned char>(printable(ch))];
  return w;
}

int MjText::height() const {
  return con_->charHeight;
}

void MjText::draw(std::string_view s, double u, double v_top, Rgb8 c) const {
  std::string text(s);
  for (char& ch : text) ch = printable(ch);
  // mjr_text places the baseline-left of the string at relative viewport coordinates
  // (y up); the bitmap font's baseline sits about a fifth of a line above its bottom.
  const double baseline_v = v_top + 0.8 * con_->charHeight;
  const float x = static_cast<float>(u / size_.width);
  const float y = static_cast<float>(1.0 - baseline_v / size_.height);
  mjr_text(mjFONT_NORMAL, text.c_str(), con_, x, y, c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
}

std::string MjText::fit(std::string_view s, int max_width) const {
  if (width(s) <= max_width) return std::string(s);
  std::string out(s);
  while (!out.empty() && width(out + "...") > max_width) out.pop_back();
  return out.empty() ? std::string() : out + "...";
}

}  // namespace garcia::render
