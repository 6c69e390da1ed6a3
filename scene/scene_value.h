#pragma once
/// Internal to scene/: scene documents (morphox/scene_value.h) as yaml-cpp trees, for the loader.

#include "morphox/scene_value.h"

namespace YAML {
class Node;
}

namespace morphox {

/// `value` as a tree the loader reads as it reads the same document parsed from a file: text
/// is a quoted scalar, numbers and true/false plain ones, null a null node. The nodes carry no
/// positions of their own (yaml-cpp gives code-built nodes line 1, column 1).
YAML::Node yaml_node_of(const SceneValue& value);

}  // namespace morphox
