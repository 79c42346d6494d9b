// Reads one SweetHome3D model (OBJ + MTL + textures) from its pack's ZIP with
// assimp, converts it to the asset frame O (see asset_library.hpp) and stretches
// it to the catalog's width, depth and height.
#pragma once

#include "sim/world/asset_library.hpp"

namespace vireloc::sim {

Result<Asset> ImportAsset(const ZipArchive& archive, const FurnitureEntry& entry,
                          int max_texture_side_px);

// The rotation from the SweetHome3D model frame (x right, y up, front towards +z)
// to O (x forward, y left, z up).
Eigen::Matrix3d SweetHomeToAssetFrame();

}  // namespace vireloc::sim
