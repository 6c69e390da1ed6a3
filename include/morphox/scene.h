#pragma once
/// The scene description: plain data loaded from a YAML scene file (docs/scene-format.md).
/// No behaviour lives here; `scene_io.h` loads it, `timeline.h` evaluates poses from it.
/// All positions are in source pixel space (origin top-left, x right, y down).

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"

namespace morphox {

struct CanvasSettings {
  /// Output size in pixels; unset = the source image's size (or, with `fit`, the fitted size).
  std::optional<std::array<int, 2>> size;
  /// Canvas position of source pixel space's origin.
  Vec2 offset{0.0, 0.0};
  /// `size: fit`: the canvas is to be sized (and placed) to hold every drawn pixel of every
  /// frame of the range, plus `margin` px on each side; `size` is then unset. Stored for the
  /// renderer: prepare refuses it for now (docs/scene-format.md "canvas").
  bool fit = false;
  /// `margin:` with `size: fit`: pixels ≥ 0 added around the fitted window.
  double margin = 0.0;
  /// Linear, premultiplied RGBA drawn where nothing is rendered.
  std::array<float, 4> background{0.0f, 0.0f, 0.0f, 0.0f};
};

struct GreenSettings {
  /// Edges (j = v_j → v_{j+1}, user order) through which the map continues outside the cage.
  std::vector<int> open_edges;
};

struct CoordinateSettings {
  CoordinateMethod method = CoordinateMethod::mean_value;
  Mapping mapping = Mapping::forward;
  /// Resolved by the loader with default_exterior(method) (scene_defaults.h): deform for
  /// mean-value, clear for harmonic and green.
  Exterior exterior = Exterior::deform;
  MeshSettings mesh;
  GreenSettings green;
};

struct SamplingSettings {
  /// Reconstruction / antialiasing filter (docs/scene-format.md `sampling`).
  Filter filter = Filter::adaptive;
  /// Softens the drawn region's edge over this many canvas pixels (≥ 0; 0 = off): a pixel's
  /// alpha is multiplied by smoothstep(0, feather, d), d the distance of its centre to the
  /// deformed boundary (docs/scene-format.md `sampling`).
  double feather = 0.0;
};

/// One step of a pose expression, applied in file order to the pose named by `from`.
struct PoseOperation {
  enum class Kind { translate, rotate, scale, move, circle, regular };
  Kind kind = Kind::translate;
  Vec2 offset{};                            ///< translate
  double degrees = 0.0;                     ///< rotate (counter-clockwise on screen); regular
  std::optional<Vec2> pivot;                ///< rotate, scale; unset = centroid of the vertices
  Vec2 factor{1.0, 1.0};                    ///< scale
  std::vector<std::pair<int, Vec2>> moves;  ///< move: vertex index (user order) → offset
  Vec2 center{};                            ///< circle, regular
  double radius = 0.0;                      ///< circle, regular
  std::string group;                        ///< vertex group the operation targets; "" = all
  SourceLocation location;
};

struct PoseSpec {
  enum class Base { rest, previous, key, vertices };
  Base base = Base::rest;
  int base_key_frame = 0;                 ///< Base::key: the frame of the key to start from
  std::vector<Vec2> vertices;             ///< Base::vertices: one per cage vertex
  std::vector<PoseOperation> operations;  ///< applied in order
  SourceLocation location;
};

/// CSS-style easing of a segment's local time; linear = (0, 0, 1, 1).
struct Easing {
  std::array<double, 4> bezier{0.0, 0.0, 1.0, 1.0};
  bool is_linear() const {
    return bezier[0] == 0.0 && bezier[1] == 0.0 && bezier[2] == 1.0 && bezier[3] == 1.0;
  }
};

struct TcbParameters {
  double tension = 0.0;
  double continuity = 0.0;
  double bias = 0.0;
};

struct Key {
  int frame = 1;
  PoseSpec pose;
  /// Interpolation of the segment that starts at this key; unset = the timeline's default.
  std::optional<Interpolation> interpolation;
  Easing ease;
  TcbParameters tcb;
  SourceLocation location;
};

struct Timeline {
  Rational fps;
  /// The frames `render` renders without --frames, in order, duplicates removed; the loader
  /// fills default_frames(keys) (scene_defaults.h) when the file gives none.
  std::vector<int> frames;
  std::string frames_spec = "";
  Interpolation interpolation = Interpolation::linear;
  std::vector<Key> keys;  ///< strictly increasing frames
};

struct OutputSettings {
  /// Frame path pattern, resolved against the scene's folder (`#` = one digit, or `%04d`).
  std::string path;
  OutputDepth depth = OutputDepth::uint8;
  /// Unset = the default of the format written (compression_for_output, scene_defaults.h);
  /// the loader fills it for the format of `path`.
  std::optional<Compression> compression;
  std::vector<Pass> passes{Pass::rgba};
  MotionBlurSettings motion_blur;
};

/// `cage: {trace: {…}}`: the rest cage is traced from the image's alpha when the scene is
/// used (renderer/trace/traced_scene.h, docs/scene-format.md "cage"). Ranges are checked there.
struct CageTrace {
  std::optional<double> alpha;  ///< threshold; unset = visible after 8-bit rounding
  double margin = 4.0;          ///< px between the visible pixels and the cage
  double tolerance = 1.0;       ///< px the simplified cage may stray beyond the grown outline
  std::optional<int> vertices;  ///< exactly this many vertices (then tolerance is searched)
  bool largest = false;         ///< only the largest shape instead of bridging all
  /// Set by load_scene once it has traced the cage (not read from the file): the wall seconds
  /// that took — reading the image's alpha, the traced-cage cache and the trace itself.
  /// prepare reports it as PrepareTimes::trace.
  double seconds = 0.0;
};

/// One key of a keyed value: the value at `frame`, and the easing of the segment that starts
/// there (linear in the value, shaped by the CSS curve like a pose key's `ease`; stepped values
/// ignore it).
template <typename T>
struct ValueKey {
  int frame = 1;
  T value{};
  Easing ease;
  SourceLocation location;
};

/// A layer field that is a constant or keyed in time (`offset`, `opacity`, `visible`,
/// docs/scene-format.md "Layers"). Evaluated by value_at (scene/keyed_value.h): before the
/// first key the first value is held, after the last the last.
template <typename T>
struct Keyed {
  T value{};                      ///< the value when `keys` is empty
  std::vector<ValueKey<T>> keys;  ///< strictly increasing frames; empty = the constant `value`
};

/// One bone of a skeleton (`skeleton.bones`, docs/scene-format.md "Skeleton"), at rest, in
/// canvas pixels.
struct Bone {
  std::string name;    ///< unique among the bones, as a layer name
  std::string parent;  ///< the bone it is carried by; empty = a root
  Vec2 head{};         ///< the point it rotates and scales about
  Vec2 tail{};         ///< head → tail is "along" the bone (not the same point as head)
  SourceLocation location;
};

/// A bone's keyed transform relative to rest: scale (along the bone and across it) and
/// rotation about the rest head, then translation.
struct BoneTransform {
  double rotate = 0.0;       ///< degrees, counter-clockwise on screen
  Vec2 translate{0.0, 0.0};  ///< canvas pixels
  Vec2 scale{1.0, 1.0};      ///< along the rest bone, across it
};

/// A two-bone IK constraint (`skeleton.ik`): rotates `bones[0]` (the parent) and `bones[1]`
/// (its child) so that the child's tail reaches the keyed target.
struct IkChain {
  std::string name;
  std::array<std::string, 2> bones;
  bool clockwise = true;  ///< `bend:` the side the joint bends to, on screen
  SourceLocation location;
};

/// An IK constraint's keyed values: the target in canvas pixels and the blend from the FK
/// rotations (0) to the IK ones (1).
struct IkTarget {
  Vec2 target{0.0, 0.0};
  double mix = 1.0;
};

/// One key of `skeleton.keys`: a whole skeleton pose (bones not named are at rest; IK
/// constraints not named have mix 0).
struct SkeletonKey {
  int frame = 1;
  std::map<std::string, BoneTransform> bones;
  std::map<std::string, IkTarget> ik;
  /// As Key::interpolation (unset = the timeline's; `arap` is refused here, and as the
  /// timeline's default it means linear for bones).
  std::optional<Interpolation> interpolation;
  Easing ease;
  TcbParameters tcb;
  SourceLocation location;
};

/// `skeleton:` (shot level, or in a single-image scene).
struct Skeleton {
  std::vector<Bone> bones;        ///< file order
  std::vector<IkChain> ik;        ///< solved in file order, after forward kinematics
  std::vector<SkeletonKey> keys;  ///< strictly increasing frames
  SourceLocation location;
};

/// `weights:` of a skinned cage (docs/scene-format.md "Skeleton"): automatic weights, each
/// vertex's overridden by an explicit list or by its group's single bone.
struct SkinWeights {
  /// Bone heat weights for the vertices not given explicitly; false: every vertex must be.
  bool automatic = true;
  /// Vertex index (user order) → bone name → weight ≥ 0 (normalised to sum 1; the sum must be
  /// positive).
  std::map<int, std::map<std::string, double>> vertices;
  /// Group name → bone: the group's vertices weighted 1 to that bone (a vertex listed in
  /// `vertices` keeps that list).
  std::map<std::string, std::string> groups;
};

/// One part of a layered shot (`layers:` in the scene, docs/scene-format.md "Layers"): an image
/// with its own cage, coordinates and keys, placed on the canvas by `offset`. The fields named
/// as Scene's mean what they mean there, in the layer's own source pixels.
struct Layer {
  /// Unique in the scene, `[A-Za-z_][A-Za-z0-9_]*`, not a pass name (rgba, st, coverage,
  /// forward, motion) nor beginning with `Crypto`.
  std::string name;
  SourceLocation location;  ///< the layer's map in the file

  std::string image;  ///< resolved against Scene::base_dir
  SourceLocation image_location;
  std::string image_colorspace;  ///< as Scene::image_colorspace; empty = what the file says
  /// `layer:` beside `image:`: one layer of a layered image file (PSD, OpenRaster), by its
  /// name in the file; empty = the file's single image (a PSD's composite). As
  /// Scene::image_layer.
  std::string image_layer;

  /// The rest cage; empty with no `cage_trace` = a layer without a cage (a static image, placed
  /// by offset, opacity and visibility only).
  std::vector<Vec2> cage;
  SourceLocation cage_location;
  std::optional<CageTrace> cage_trace;  ///< `cage: {trace: …}`; `cage` filled when traced
  std::map<std::string, std::vector<int>> groups;
  CoordinateSettings coordinates;
  SamplingSettings sampling;
  /// As Timeline::keys, in the shot's frames; interpolated with Timeline::interpolation as
  /// the default.
  std::vector<Key> keys;

  /// Where the layer's source pixel (0, 0) lands on the canvas (for a layer with a parent:
  /// relative to the parent's offset).
  Keyed<Vec2> offset;
  /// Multiplies the layer's own premultiplied RGBA (not inherited by children); in [0, 1].
  Keyed<double> opacity{1.0, {}};
  /// Stepped: whether the layer is drawn from each key's frame on.
  Keyed<bool> visible{true, {}};
  /// The name of the layer whose deformation this one rides on; empty = none.
  std::string parent;
  /// `attach: BONE`: the layer follows that bone's transform rigidly; empty = none.
  std::string attach;
  /// How the skeleton skins the cage (a layer with a cage and no parent or attach, in a scene
  /// with a skeleton).
  SkinWeights weights;

  bool has_cage() const { return !cage.empty() || cage_trace.has_value(); }
};

/// One key of the draw order (`order:`): from `frame` on (stepped), the layers drawn back to
/// front, every layer exactly once.
struct OrderKey {
  int frame = 1;
  std::vector<std::string> layers;  ///< layer names, back to front
  SourceLocation location;
};

struct Scene {
  std::string file = "-";      ///< the scene path as given ("-" = standard input)
  std::string base_dir = ".";  ///< folder relative paths resolve against
  int version = 1;

  std::string image;  ///< source image path, resolved against base_dir
  SourceLocation image_location;
  /// Colour space of the source's pixel values (`image_colorspace:`): an OIIO built-in name
  /// (linear, sRGB, Rec709, GammaX.Y) or, with $OCIO set, a name of that config. Empty = what
  /// the file says (untagged 8/16-bit files are sRGB, float files linear). Checked when the
  /// image is read (the names depend on the colour library, which the scene does not use).
  std::string image_colorspace;
  /// One layer of a layered image file (PSD, OpenRaster: renderer/image/layered_image.h), by
  /// its name in the file: the source is that layer's own rectangle of pixels as stored (its
  /// offset in the file is not applied, nor its opacity, visibility or blend mode). Set from a
  /// layer's `layer:` by layer_scene (scene/layers.h); a single-image scene file has no such
  /// key. Empty = the file's single image (for a PSD, its flattened composite); a layered file
  /// that has no composite (OpenRaster) is then refused.
  std::string image_layer;

  CanvasSettings canvas;
  std::vector<Vec2> cage;  ///< rest cage, user's vertex order
  SourceLocation cage_location;
  /// Set for `cage: {trace: …}`: `cage` stays empty until resolve_traced_cage fills it.
  std::optional<CageTrace> cage_trace;
  std::map<std::string, std::vector<int>> groups;  ///< named vertex groups (user order)

  CoordinateSettings coordinates;
  SamplingSettings sampling;
  Timeline timeline;
  OutputSettings output;
  SourceLocation output_location;

  /// `layers:`, back to front by default. Empty: a single-image scene (image, cage, groups,
  /// coordinates, sampling and timeline.keys above). Not empty: those stay empty or at their
  /// defaults, and each layer has its own; timeline keeps fps, frames and interpolation.
  std::vector<Layer> layers;
  /// Draw-order keys, frames strictly increasing; empty = the order of `layers` at every frame.
  std::vector<OrderKey> order;

  /// `skeleton:`; unset = no rig (the scene behaves as without one).
  std::optional<Skeleton> skeleton;
  /// A single-image scene's `weights:` (a layer's own in a layer_scene).
  SkinWeights weights;
  /// Whether the cage of this single-image scene is skinned by `skeleton` (set by the loader
  /// for a single-image scene with a skeleton, and by layer_scene for a skinned layer).
  bool skinned = false;
  /// Canvas position of the skinned cage's source pixel (0, 0) (canvas.offset for a
  /// single-image scene; the layer's offset in a layer_scene): bones are in canvas pixels.
  Keyed<Vec2> skin_offset;

  /// Where each field was written, by its path in the file: "coordinates.method",
  /// "timeline.keys[2].pose.move.3", "output.passes[1]" (sequence indices count from 0).
  /// Filled by the loader; empty for scenes built in code. See `location_of` (load.h).
  std::map<std::string, SourceLocation> locations;
};

}  // namespace morphox
