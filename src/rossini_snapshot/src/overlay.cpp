#include "rossini_snapshot/overlay.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rossini_snapshot {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::vector<std::string> overlayLines(const OverlayState& state) {
  std::vector<std::string> lines;
  lines.push_back("t = " + fixed(state.sim_time, 3) + " s");
  if (state.cbf) {
    const CbfOverlay& c = *state.cbf;
    lines.push_back(std::string("CBF-QP ") + (c.enabled ? "on" : "off") + " | mode " + (c.mode.empty() ? "-" : c.mode));
    lines.push_back("R = " + fixed(c.radius, 2) + " m | |x_ee - centre| = " +
                    (std::isfinite(c.distance) ? fixed(c.distance, 3) + " m" : std::string("n/a")));
    lines.push_back("min h_s = " +
                    (std::isfinite(c.min_safety_h) ? fixed(c.min_safety_h, 3) + " m" : std::string("n/a")));
    if (!state.human_task && state.robot_tasks.empty() && !state.alpha && !state.d_min) return lines;
  }

  std::string human = "n/a";
  if (state.human_task) human = state.human_task->empty() ? "-" : *state.human_task;
  const std::string robot = state.robot_tasks.empty() ? "-" : join(state.robot_tasks);
  lines.push_back("tasks: human " + human + " | robot " + robot);

  lines.push_back("alpha = " + (state.alpha ? fixed(*state.alpha, 2) : std::string("n/a")));

  std::string d_min = "n/a";
  if (state.d_min) d_min = std::isfinite(*state.d_min) ? fixed(*state.d_min, 3) + " m" : std::string("inf (no human)");
  if (!state.separation_valid) d_min += " [invalid]";
  if (state.stop) d_min += " [STOP]";
  lines.push_back("d_min = " + d_min);
  return lines;
}

void drawOverlay(QImage& image, const std::vector<std::string>& lines) {
  if (lines.empty() || image.isNull()) return;
  QPainter painter(&image);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font("monospace");
  font.setStyleHint(QFont::TypeWriter);
  font.setPixelSize(std::clamp(image.height() / 32, 10, 28));
  painter.setFont(font);

  const QFontMetrics metrics(font);
  const int margin = metrics.height() / 3;
  int width = 0;
  for (const auto& line : lines) width = std::max(width, metrics.horizontalAdvance(QString::fromStdString(line)));
  const int height = metrics.height() * static_cast<int>(lines.size());
  painter.fillRect(0, 0, width + 2 * margin, height + 2 * margin, QColor(0, 0, 0, 160));

  painter.setPen(Qt::white);
  int y = margin + metrics.ascent();
  for (const auto& line : lines) {
    painter.drawText(margin, y, QString::fromStdString(line));
    y += metrics.height();
  }
}

}  // namespace rossini_snapshot
