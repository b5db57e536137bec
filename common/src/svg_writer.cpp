#include "mrp/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrp {
namespace {

std::string colour(std::size_t i) {
  // Golden-angle hues keep neighbouring ids apart.
  const double hue = std::fmod(static_cast<double>(i) * 137.508, 360.0);
  std::ostringstream s;
  s << "hsl(" << static_cast<int>(hue) << ",70%,45%)";
  return s.str();
}

std::string escape(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

void drawFog(std::ostringstream& svg, const Grid& grid, const SvgOptions& options, double cell,
             double header, double duration_s) {
  svg << "<g fill=\"#9aa7b8\">";
  for (Cell c = 0; c < grid.size() && c < static_cast<Cell>(options.revealed_at.size()); ++c) {
    const int t = options.revealed_at[static_cast<std::size_t>(c)];
    if (t >= 0 && !options.animate) continue;  // a still picture shows the end
    const Point p = grid.pointOf(c);
    svg << "<rect x=\"" << p.x * cell << "\" y=\"" << p.y * cell + header << "\" width=\"" << cell
        << "\" height=\"" << cell << "\" opacity=\"0.8\">";
    if (t >= 0) {
      const double at = std::min(
          1.0, static_cast<double>(t) * options.tick_ms / 1000.0 / std::max(duration_s, 1e-9));
      svg << "<animate attributeName=\"opacity\" dur=\"" << duration_s
          << "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"0.8;0\" keyTimes=\"0;"
          << std::max(at, 1e-3) << "\"/>";
    }
    svg << "</rect>";
  }
  svg << "</g>\n";
}

/// A robot's formation slot, tick by tick: a hollow dashed dot, hidden at ticks without one
/// (where it stays at its last place). One discrete keyframe per tick, then hidden.
void drawSlot(std::ostringstream& svg, const std::vector<std::optional<Point>>& track,
              const std::string& col, double cell, double header, double duration_s,
              std::size_t horizon) {
  if (std::none_of(track.begin(), track.end(), [](const auto& p) { return p.has_value(); })) return;
  std::ostringstream xs, ys, shown;
  for (auto* values : {&xs, &ys}) {
    values->setf(std::ios::fixed);
    values->precision(1);
  }
  Point last{0, 0};
  for (std::size_t t = 0; t <= horizon; ++t) {
    const std::optional<Point> p = track[std::min(t, track.size() - 1)];
    if (p) last = *p;
    xs << (last.x + 0.5) * cell << ';';
    ys << (last.y + 0.5) * cell + header << ';';
    shown << (p ? 1 : 0) << ';';
  }
  xs << (last.x + 0.5) * cell;
  ys << (last.y + 0.5) * cell + header;
  shown << 0;
  svg << "<circle r=\"" << cell * 0.22 << "\" fill=\"none\" stroke=\"" << col
      << "\" stroke-dasharray=\"2,2\" stroke-width=\"" << std::max(1.0, cell * 0.06) << "\">";
  const std::pair<const char*, const std::ostringstream*> animations[] = {
      {"cx", &xs}, {"cy", &ys}, {"opacity", &shown}};
  for (const auto& [attr, values] : animations) {
    svg << "<animate attributeName=\"" << attr << "\" dur=\"" << duration_s
        << "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"" << values->str()
        << "\"/>";
  }
  svg << "</circle>\n";
}

}  // namespace

std::string renderSvg(const Instance& instance, const std::vector<Path>& paths,
                      const SvgOptions& options) {
  const Grid& grid = instance.grid;
  const double cell =
      std::clamp(static_cast<double>(options.max_width_px) / grid.width(), 2.0, 32.0);
  const double header = options.title.empty() ? 0.0 : 24.0;
  const double width = cell * grid.width();
  const double height = cell * grid.height() + header;
  const auto cx = [&](Cell c) { return (grid.pointOf(c).x + 0.5) * cell; };
  const auto cy = [&](Cell c) { return (grid.pointOf(c).y + 0.5) * cell + header; };

  std::ostringstream svg;
  svg.setf(std::ios::fixed);
  svg.precision(1);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (!options.title.empty()) {
    svg << "<text x=\"4\" y=\"17\" font-family=\"sans-serif\" font-size=\"14\">"
        << escape(options.title) << "</text>\n";
  }
  // Obstacles as one path of unit squares keeps big maps small.
  svg << "<path fill=\"#3a3a3a\" d=\"";
  for (Cell c = 0; c < grid.size(); ++c) {
    if (grid.passable(c)) continue;
    const Point p = grid.pointOf(c);
    svg << 'M' << p.x * cell << ',' << p.y * cell + header << 'h' << cell << 'v' << cell << 'h'
        << -cell << 'z';
  }
  svg << "\"/>\n";
  if (cell >= 8) {
    svg << "<g stroke=\"#e4e4e4\" stroke-width=\"0.5\">";
    for (int x = 0; x <= grid.width(); ++x) {
      svg << "<line x1=\"" << x * cell << "\" y1=\"" << header << "\" x2=\"" << x * cell
          << "\" y2=\"" << height << "\"/>";
    }
    for (int y = 0; y <= grid.height(); ++y) {
      svg << "<line x1=\"0\" y1=\"" << y * cell + header << "\" x2=\"" << width << "\" y2=\""
          << y * cell + header << "\"/>";
    }
    svg << "</g>\n";
  }

  std::size_t horizon = 1;
  for (const Path& p : paths)
    horizon = std::max(horizon, p.size());
  const double duration_s = static_cast<double>(horizon) * options.tick_ms / 1000.0 + 1.0;
  if (!options.revealed_at.empty()) drawFog(svg, grid, options, cell, header, duration_s);
  const double r = cell * 0.35;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const Agent& agent = instance.agents[i];
    const std::string col = colour(i < options.colour_group.size() ? options.colour_group[i] : i);
    const bool ring = i < options.ringed.size() && options.ringed[i];
    const Path empty;
    const Path& path = i < paths.size() ? paths[i] : empty;
    svg << "<g><title>robot " << agent.id << "</title>\n";
    if (path.size() > 1) {
      svg << "<polyline fill=\"none\" stroke=\"" << col
          << "\" stroke-opacity=\"0.55\" stroke-width=\"" << std::max(1.0, cell * 0.12)
          << "\" points=\"";
      for (const Cell c : path)
        svg << cx(c) << ',' << cy(c) << ' ';
      svg << "\"/>\n";
    }
    if (agent.goal != kNoCell) {
      svg << "<rect x=\"" << cx(agent.goal) - r << "\" y=\"" << cy(agent.goal) - r << "\" width=\""
          << 2 * r << "\" height=\"" << 2 * r << "\" fill=\"none\" stroke=\"" << col
          << "\" stroke-width=\"" << std::max(1.0, cell * 0.08) << "\"/>\n";
    }
    const Cell first = path.empty() ? agent.start : path.front();
    svg << "<circle cx=\"" << cx(first) << "\" cy=\"" << cy(first) << "\" r=\"" << r << "\" fill=\""
        << col << '"';
    if (ring) svg << " stroke=\"#111\" stroke-width=\"" << std::max(1.0, cell * 0.12) << '"';
    svg << '>';
    if (options.animate && path.size() > 1) {
      // One keyframe per tick, holding at the end: robots stay at their last cell.
      for (const char* attr : {"cx", "cy"}) {
        svg << "<animate attributeName=\"" << attr << "\" dur=\"" << duration_s
            << "s\" repeatCount=\"indefinite\" calcMode=\"linear\" values=\"";
        for (std::size_t t = 0; t < horizon; ++t) {
          const Cell c = cellAt(path, static_cast<int>(t));
          svg << (attr[1] == 'x' ? cx(c) : cy(c)) << ';';
        }
        svg << (attr[1] == 'x' ? cx(path.back()) : cy(path.back())) << "\"/>";
      }
    }
    svg << "</circle>\n";
    if (options.animate && i < options.slots.size())
      drawSlot(svg, options.slots[i], col, cell, header, duration_s, horizon);
    if (cell >= 14) {
      svg << "<text x=\"" << cx(agent.goal) << "\" y=\"" << cy(agent.goal) + r * 0.45
          << "\" font-family=\"sans-serif\" font-size=\"" << r * 1.1
          << "\" text-anchor=\"middle\" fill=\"" << col << "\">" << agent.id << "</text>\n";
    }
    svg << "</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace mrp
