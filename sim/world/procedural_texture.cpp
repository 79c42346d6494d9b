#include "sim/world/procedural_texture.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vireloc::sim {
namespace {

// A periodic lattice of random values, interpolated smoothly: wraps at `cells`.
class ValueNoise {
 public:
  ValueNoise(int cells, std::mt19937& rng) : cells_(cells), values_(cells * cells) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float& v : values_) v = unit(rng);
  }
  // u, v in [0, 1): the whole texture.
  float At(float u, float v) const {
    const float x = u * cells_, y = v * cells_;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = Smooth(x - x0), fy = Smooth(y - y0);
    const float a = Value(x0, y0), b = Value(x0 + 1, y0), c = Value(x0, y0 + 1), d = Value(x0 + 1, y0 + 1);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
  }

 private:
  static float Smooth(float t) { return t * t * (3 - 2 * t); }
  float Value(int x, int y) const {
    x = ((x % cells_) + cells_) % cells_;
    y = ((y % cells_) + cells_) % cells_;
    return values_[y * cells_ + x];
  }
  int cells_;
  std::vector<float> values_;
};

// Sum of octaves from `first_cells` cells upwards, in [0, 1].
class Fractal {
 public:
  Fractal(int first_cells, int octaves, std::mt19937& rng) {
    for (int o = 0, cells = first_cells; o < octaves; ++o, cells *= 2) layers_.emplace_back(cells, rng);
  }
  float At(float u, float v) const {
    float sum = 0.0f, weight = 0.5f, total = 0.0f;
    for (const ValueNoise& layer : layers_) {
      sum += weight * layer.At(u, v);
      total += weight;
      weight *= 0.55f;
    }
    return sum / total;
  }

 private:
  std::vector<ValueNoise> layers_;
};

struct Rgb {
  float r, g, b;
};

Rgb Grey(float value) { return {value, value, value}; }

// Floor or ceiling tiles: 4x4 tiles with dark grout and a per-tile shade.
Rgb Tiles(float u, float v, const Fractal& noise, const std::vector<float>& shade) {
  const int tiles = 4;
  const float x = u * tiles, y = v * tiles;
  const float fx = x - std::floor(x), fy = y - std::floor(y);
  const bool grout = fx < 0.03f || fy < 0.03f;
  const int index = static_cast<int>(std::floor(y)) * tiles + static_cast<int>(std::floor(x));
  const float base = grout ? 0.45f : shade[index % shade.size()];
  return Grey(base * (0.85f + 0.3f * noise.At(u, v)));
}

Rgb Bricks(float u, float v, const Fractal& noise, const std::vector<float>& shade) {
  const int rows = 16, columns = 8;
  const float y = v * rows;
  const int row = static_cast<int>(std::floor(y));
  const float x = u * columns + (row % 2 == 0 ? 0.0f : 0.5f);
  const float fx = x - std::floor(x), fy = y - row;
  if (fx < 0.04f || fy < 0.08f) return Grey(0.75f * (0.9f + 0.2f * noise.At(u, v)));
  const int index = row * columns + (static_cast<int>(std::floor(x)) % columns);
  const float s = shade[index % shade.size()] * (0.8f + 0.4f * noise.At(u, v));
  return {s, s * 0.55f, s * 0.42f};
}

Rgb Planks(float u, float v, const Fractal& grain, const std::vector<float>& shade) {
  const int boards = 6;
  const float x = u * boards;
  const int board = static_cast<int>(std::floor(x));
  const float fx = x - board;
  if (fx < 0.02f) return Grey(0.3f);
  const float ring = 0.5f + 0.5f * std::sin(40.0f * v + 8.0f * grain.At(u * 0.3f, v));
  const float s = shade[board % shade.size()] * (0.75f + 0.25f * ring);
  return {s, s * 0.75f, s * 0.5f};
}

Rgb Pixel(ProceduralPattern pattern, float u, float v, const Fractal& coarse, const Fractal& fine,
          const std::vector<float>& shade, const std::vector<float>& speckle, int index) {
  switch (pattern) {
    case ProceduralPattern::kTiles:
      return Tiles(u, v, fine, shade);
    case ProceduralPattern::kCarpet: {
      const float fibre = speckle[index];
      return Grey(0.55f + 0.25f * coarse.At(u, v) + 0.2f * fibre);
    }
    case ProceduralPattern::kConcrete: {
      const float spot = speckle[index] > 0.985f ? -0.25f : 0.0f;
      return Grey(0.55f + 0.35f * coarse.At(u, v) + 0.1f * fine.At(u, v) + spot);
    }
    case ProceduralPattern::kAsphalt: {
      const float grain = speckle[index];
      return Grey(0.35f + 0.15f * coarse.At(u, v) + 0.3f * grain * grain);
    }
    case ProceduralPattern::kBricks:
      return Bricks(u, v, fine, shade);
    case ProceduralPattern::kPlanks:
      return Planks(u, v, fine, shade);
    case ProceduralPattern::kGrass: {
      const float blade = speckle[index];
      const float g = 0.45f + 0.3f * coarse.At(u, v) + 0.25f * blade;
      return {g * 0.55f, g, g * 0.4f};
    }
    case ProceduralPattern::kStripes: {
      // Diagonal warning stripes (4 pairs per tile, so they wrap), worn by noise.
      const float phase = 4.0f * (u + v);
      const bool dark = phase - std::floor(phase) < 0.5f;
      return Grey((dark ? 0.12f : 0.95f) * (0.85f + 0.15f * fine.At(u, v)));
    }
    case ProceduralPattern::kNoise:
    default:
      return Grey(0.5f + 0.5f * coarse.At(u, v));
  }
}

}  // namespace

render::Texture MakeProceduralTexture(ProceduralPattern pattern, std::uint32_t seed, int side_px) {
  std::mt19937 rng(seed);
  const Fractal coarse(4, 6, rng);
  const Fractal fine(16, 4, rng);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> shade(64);
  for (float& s : shade) s = 0.7f + 0.3f * unit(rng);
  std::vector<float> speckle(static_cast<std::size_t>(side_px) * side_px);
  for (float& s : speckle) s = unit(rng);

  render::Texture texture;
  texture.width_px = side_px;
  texture.height_px = side_px;
  texture.rgb.resize(static_cast<std::size_t>(side_px) * side_px * 3);
  for (int row = 0; row < side_px; ++row) {
    for (int column = 0; column < side_px; ++column) {
      const int index = row * side_px + column;
      const Rgb c = Pixel(pattern, (column + 0.5f) / side_px, (row + 0.5f) / side_px, coarse, fine,
                          shade, speckle, index);
      std::uint8_t* out = texture.rgb.data() + static_cast<std::size_t>(index) * 3;
      out[0] = static_cast<std::uint8_t>(std::clamp(c.r, 0.0f, 1.0f) * 255.0f + 0.5f);
      out[1] = static_cast<std::uint8_t>(std::clamp(c.g, 0.0f, 1.0f) * 255.0f + 0.5f);
      out[2] = static_cast<std::uint8_t>(std::clamp(c.b, 0.0f, 1.0f) * 255.0f + 0.5f);
    }
  }
  return texture;
}

}  // namespace vireloc::sim
