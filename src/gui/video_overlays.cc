#include "gui/video_overlays.h"

#include "gui/display_format.h"

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include <QFontMetrics>
#include <QPolygonF>

namespace lookout::gui {
namespace {

QPolygonF Mapped(const QTransform& t, const std::vector<QPointF>& points) {
  QPolygonF out;
  out.reserve(static_cast<int>(points.size()));
  for (const QPointF& p : points) out << t.map(p);
  return out;
}

// Pixel-edge box [u_min, u_max] x [v_min, v_max] (centres at integers) on screen.
QRectF BoxOnScreen(const QTransform& t, double u_min, double v_min, double u_max, double v_max) {
  return t.mapRect(QRectF(QPointF(u_min - 0.5, v_min - 0.5), QPointF(u_max + 0.5, v_max + 0.5)));
}

void PaintPoints(QPainter& painter, const QTransform& t, const std::vector<QPointF>& points,
                 const QColor& color, double size_px) {
  if (points.empty()) return;
  QPen pen(color, size_px);
  pen.setCapStyle(Qt::SquareCap);
  painter.setPen(pen);
  painter.drawPoints(Mapped(t, points));
}

void PaintMatches(QPainter& painter, const QTransform& t, const std::vector<QPointF>& points,
                  const QColor& color) {
  painter.setPen(QPen(color, 1.5));
  painter.setBrush(Qt::NoBrush);
  for (const QPointF& p : points) {
    const QPointF s = t.map(p);
    painter.drawRect(QRectF(s.x() - 2.5, s.y() - 2.5, 5.0, 5.0));
  }
}

void PaintClusters(QPainter& painter, const QTransform& t, const std::vector<Cluster>& clusters,
                   const QColor& color) {
  QPen pen(color, 1.2, Qt::DashLine);
  painter.setPen(pen);
  painter.setBrush(Qt::NoBrush);
  for (const Cluster& c : clusters) {
    painter.drawRect(BoxOnScreen(t, c.u_min_px, c.v_min_px, c.u_max_px, c.v_max_px));
  }
}

// Where a label of `size` goes near `box`: above it, else below, else stacked above the
// labels in the way; inside `clip` and clear of `taken` where possible.
QRectF PlaceLabel(const QRectF& box, const QSizeF& size, const QRectF& clip,
                  const std::vector<QRectF>& taken) {
  const auto fit = [&clip](QRectF r) {
    if (r.right() > clip.right()) r.moveRight(clip.right() - 2);
    if (r.left() < clip.left()) r.moveLeft(clip.left() + 2);
    if (r.top() < clip.top()) r.moveTop(clip.top() + 2);
    if (r.bottom() > clip.bottom()) r.moveBottom(clip.bottom() - 2);
    return r;
  };
  const auto collides = [&taken](const QRectF& r) {
    for (const QRectF& t : taken) {
      if (t.intersects(r)) return true;
    }
    return false;
  };
  QRectF above(QPointF(0, 0), size);
  above.moveBottomLeft(QPointF(box.left(), box.top() - 3));
  QRectF below(QPointF(0, 0), size);
  below.moveTopLeft(QPointF(box.left(), box.bottom() + 3));
  QRectF right(QPointF(0, 0), size);
  right.moveCenter(QPointF(box.right() + 4 + size.width() / 2, box.center().y()));
  QRectF left(QPointF(0, 0), size);
  left.moveCenter(QPointF(box.left() - 4 - size.width() / 2, box.center().y()));
  for (const QRectF& candidate : {fit(above), fit(below), fit(right), fit(left)}) {
    if (!collides(candidate)) return candidate;
  }
  QRectF stacked = fit(above);
  for (int tries = 0; tries < 8 && collides(stacked); ++tries) {
    stacked = fit(stacked.translated(0, -(size.height() + 2)));
  }
  return stacked;
}

// `frame`: the label's border (the selection's or an alert's colour), none when null.
void PaintLabel(QPainter& painter, const QRectF& box, const QString& text, const QRectF& clip,
                const DisplayColors& colors, const QColor* frame, std::vector<QRectF>* taken) {
  const QFontMetrics metrics(painter.font());
  const QRectF text_rect =
      metrics.boundingRect(QRect(0, 0, 1000, 1000), Qt::AlignLeft | Qt::AlignTop, text);
  const QRectF label =
      PlaceLabel(box, QSizeF(text_rect.width() + 10, text_rect.height() + 6), clip, *taken);
  taken->push_back(label);
  // A leader line when the label had to move away from its box.
  if (!label.adjusted(-4, -4, 4, 4).intersects(box)) {
    painter.setPen(QPen(colors.label_text, 1.0));
    const bool label_above = label.center().y() < box.center().y();
    const QPointF from(box.center().x(), label_above ? box.top() : box.bottom());
    const QPointF to(std::clamp(from.x(), label.left(), label.right()),
                     label_above ? label.bottom() : label.top());
    painter.drawLine(from, to);
  }
  painter.setPen(frame ? QPen(*frame, 2.0) : QPen(Qt::NoPen));
  painter.setBrush(colors.label_background);
  painter.drawRoundedRect(label, 3, 3);
  painter.setPen(colors.label_text);
  painter.drawText(label.adjusted(5, 3, -5, -3), Qt::AlignLeft | Qt::AlignTop, text);
}

void PaintTargets(QPainter& painter, const OverlayPane& pane, const FrameResult& result,
                  int selected_id, const DisplayColors& colors, const TargetAlertMarks& marks) {
  const std::vector<Target>& targets = result.targets;
  std::map<int, QString> names;  // fused targets: the AIS name, or the MMSI until it arrives
  for (const TargetIdentity& i : result.identities) {
    if (i.source != TargetSource::kFused) continue;
    names[i.target_id] = i.name.empty() ? QString::number(i.mmsi) : QString::fromStdString(i.name);
  }
  const auto box_of = [&pane](const Target& t) {
    return BoxOnScreen(pane.image_to_widget, t.u_min_px, t.v_min_px, t.u_max_px, t.v_max_px)
        .adjusted(-3, -3, 3, 3);
  };
  // Boxes first, then the labels over them; the selected target's label is placed first so
  // it keeps the place next to its box, then the alerted targets' so theirs stay near too.
  const Target* selected = nullptr;
  std::vector<std::optional<QColor>> alert_colors;
  alert_colors.reserve(targets.size());
  for (const Target& target : targets) {
    if (target.id == selected_id) selected = &target;
    alert_colors.push_back(marks.ColorOf(target.id, colors));
    const std::optional<QColor>& alert = alert_colors.back();
    const bool is_selected = target.id == selected_id;
    QPen pen(alert         ? *alert
             : is_selected ? colors.selected
                           : colors.target_box,
             alert         ? 3.0
             : is_selected ? 3.0
                           : 1.8);
    if (target.state == TrackState::kAcquiring) pen.setStyle(Qt::DashLine);
    if (target.state == TrackState::kLost) pen.setStyle(Qt::DotLine);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    const QRectF box = box_of(target);
    painter.drawRect(box);
    if (alert) {  // doubled: an alert reads at a glance, whatever the picture behind
      painter.drawRect(box.adjusted(-4, -4, 4, 4));
      if (is_selected) {
        painter.setPen(QPen(colors.selected, 2.0));
        painter.drawRect(box.adjusted(-8, -8, 8, 8));
      }
    }
  }
  std::vector<QRectF> taken;
  const auto label = [&](size_t i) {
    const Target& target = targets[i];
    const std::optional<QColor>& alert = alert_colors[i];
    const QColor* frame = alert ? &*alert : target.id == selected_id ? &colors.selected : nullptr;
    const auto name = names.find(target.id);
    PaintLabel(painter, box_of(target),
               TargetLabel(target, name == names.end() ? QString() : name->second,
                           result.own_ship.heading_deg),
               pane.clip, colors, frame, &taken);
  };
  if (selected) label(static_cast<size_t>(selected - targets.data()));
  for (size_t i = 0; i < targets.size(); ++i) {
    if (&targets[i] != selected && marks.alerted.count(targets[i].id)) label(i);
  }
  for (size_t i = 0; i < targets.size(); ++i) {
    if (&targets[i] != selected && !marks.alerted.count(targets[i].id)) label(i);
  }
}

}  // namespace

QString TargetLabel(const Target& target, const QString& ais_name,
                    const std::optional<double>& heading_deg) {
  // The vector in parentheses until it is valid: provisional.
  QString vector = QStringLiteral("%1  %2").arg(FormatSpeed(target.speed_kn),
                                                FormatDirection(target.course_deg, heading_deg));
  if (!target.vector_valid) vector = QStringLiteral("(%1)").arg(vector);
  QString text = QStringLiteral("%1  %2  %3\n%4")
                     .arg(target.id)
                     .arg(FormatRangeNm(target.range_m),
                          FormatDirection(target.bearing_deg, heading_deg), vector);
  if (!ais_name.isEmpty()) text += QLatin1Char('\n') + ais_name;
  return text;
}

void PaintOverlays(QPainter& painter, const OverlayPane& pane, const DisplayFrame& frame,
                   const OverlaySwitches& switches, int selected_id, const DisplayColors& colors,
                   const TargetAlertMarks& marks) {
  painter.save();
  painter.setClipRect(pane.clip);
  painter.setRenderHint(QPainter::Antialiasing);
  const QTransform& t = pane.image_to_widget;
  const OverlayGeometry& overlay = frame.overlay;
  const int side = pane.left ? 0 : 1;
  if (switches.horizon && overlay.horizon[side]) {
    painter.setPen(QPen(colors.horizon, 1.5, Qt::DashLine));
    painter.drawLine(t.map(*overlay.horizon[side]));
  }
  if (switches.horizon) {  // the hull reference points that fixed the camera's rotation
    painter.setPen(QPen(colors.horizon, 1.5));
    for (const QPointF& p : overlay.hull_marks[side]) {
      const QPointF c = t.map(p);
      painter.drawLine(c - QPointF(6, 0), c + QPointF(6, 0));
      painter.drawLine(c - QPointF(0, 6), c + QPointF(0, 6));
    }
  }
  if (switches.salient && pane.left) {
    PaintPoints(painter, t, overlay.salient_rising, colors.salient_rising, 2.5);
    PaintPoints(painter, t, overlay.salient_falling, colors.salient_falling, 2.5);
  }
  if (switches.matches) {
    PaintMatches(painter, t, pane.left ? overlay.match_left : overlay.match_right, colors.match);
  }
  if (frame.result && pane.left) {
    if (switches.clusters) PaintClusters(painter, t, frame.result->clusters, colors.cluster);
    if (switches.targets) PaintTargets(painter, pane, *frame.result, selected_id, colors, marks);
  }
  painter.restore();
}

}  // namespace lookout::gui
