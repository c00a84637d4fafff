/// OglModel: SOFA's visual model, a surface drawn in snapshots. Two ways:
///
/// * its own vertices (SOFA's usual scene): `position` (or `src="@loader"`,
///   which also gives `triangles`, `quads`, `normals` and `texcoords`), placed
///   once by the legacy transforms (VisualPlacement.h). It is a MappingOutput:
///   a mapping (`<BarycentricMapping input="@.." output="@Visual"/>`) reads its
///   rest vertices (the placed ones) at init and gives it the current ones
///   after every step; without a mapping it stays where it was loaded;
/// * no vertices of its own (the paper's scenes): it draws the mechanical
///   state in context, as SOFA's OglModel under an IdentityMapping would, with
///   the triangles of the topology in context, or the boundary surface of its
///   tetrahedra (framework/topology/BoundarySurface.h; a container's triangle
///   list also holds the inner faces).
///
/// Quads are drawn as two triangles (0 1 2, 0 2 3). Normals are per vertex,
/// area-weighted over the current triangles, recomputed for every frame
/// (SOFA's updateNormals; `updateNormals="false"` draws the given `normal`s).
/// Colour: `color` (VisualColor.h), or SOFA's `material` (VisualMaterial.h),
/// or a colour map of `colorField` (ScalarColoring.h); `texturename`, a PNG,
/// is sampled at `texcoords` and multiplies the colour (white when neither
/// color nor material is written); without texcoords it is not drawn (a notice). `lighting="false"` draws the colours
/// unshaded, exactly as given.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "components/visual/OglModelFaces.h"
#include "components/visual/OpenGLStateFields.h"
#include "components/visual/ScalarColoring.h"
#include "components/visual/VisualColor.h"
#include "components/visual/VisualMaterial.h"
#include "components/visual/VisualPlacement.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/Mapping.h"
#include "framework/mechanics/MappingOutput.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/Image.h"
#include "framework/render/TextureFile.h"
#include "framework/render/VisualModel.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

/// True when the scene wrote the field, linked it, or src="@..." made it follow a same-named field.
bool given(const BaseData& field) {
    return field.isSet() || field.source() != nullptr;
}

Rule<std::string> normalsAttributeRule() {
    return {"0/1, or a list of vectors", [](const std::string& v) {
                if (text::parseBool(text::trim(v)))
                    return std::string();
                try {
                    (void)ValueTraits<std::vector<Vec3>>::parse(v);
                    return std::string();
                } catch (const ParseError& e) {
                    return std::string("must be 0/1 (SOFA's useNormals) or a list of vectors (the normals): ") +
                           e.what();
                }
            }};
}

class OglModel final : public VisualModel, public MappingOutput {
public:
    Data<std::string> d_color{this, "color", "0.2 0.45 0.85",
                              "surface colour: a name, 'r g b [a]' in [0, 1] or '#rrggbb'", colorRule()};
    Data<std::string> d_material{
        this, "material", "",
        "SOFA's material, e.g. 'Default Diffuse 1 1 0 0 1 Ambient 1 0.2 0 0 1 Specular 0 1 0 0 "
        "1 Emissive 0 1 0 0 1 Shininess 0 45'; empty: the default shading of color",
        materialRule()};
    Data<FilePath> d_texture{
        this, "texturename", FilePath(),
        "image (PNG, or BMP of 24 or 32 bits) sampled at texcoords, relative to the scene; empty: none"};
    Link<Base> l_src{this, "src",
                     "object whose same-named fields (position, triangles, quads, texcoords) and normals "
                     "this model takes, e.g. a mesh loader",
                     "object", BaseLink::Role::Source};
    Data<std::vector<Vec3>> d_position{this, "position", {}, "the model's own vertices (m); empty: the state's points"};
    Data<std::vector<Vec3>> d_vertices{
        this, "vertices", {}, "SOFA's split vertices; accepted when equal to position (or alone)"};
    Data<std::vector<Triangle>> d_triangles{
        this, "triangles", {}, "triangles of the vertices; empty: the topology's in context"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "quads of the vertices, drawn as two triangles"};
    Data<std::vector<Edge>> d_edges{this,
                                    "edges",
                                    {},
                                    "lines drawn as thin tubes (radius 0.2 % of the model's size); only when "
                                    "written: src does not give them, as in SOFA"};
    Data<std::vector<Vec3>> d_normal{this, "normal", {}, "one normal per vertex; empty: src's normals, if any"};
    Data<bool> d_useNormals{this, "useNormals", true, "take src's normals (SOFA's useNormals)"};
    Data<std::string> d_normalsAttribute{this, "normalsAttribute", "",
                                         "SOFA's attribute 'normals' (written so): 0/1 sets useNormals, as SOFA's "
                                         "parse() reads it; a list of vectors is taken as 'normal'",
                                         normalsAttributeRule()};
    Data<bool> d_updateNormals{this, "updateNormals", true,
                               "recompute the normals from the current vertices every frame; false: draw 'normal'"};
    Data<std::vector<Vec2>> d_texcoords{this, "texcoords", {}, "texture coordinates (u, v), one per vertex"};
    Data<std::vector<Index>> d_vertPosIdx{this,
                                          "vertPosIdx",
                                          {},
                                          "per vertex, the position it shows (SOFA's field, from a loader with "
                                          "handleSeams): a mapping then gives the positions, one per index, and the "
                                          "vertices that share one follow it together"};
    Data<Vec2> d_scaleTex{this, "scaleTex", Vec2(1, 1), "scale of the texture coordinates (before translationTex)"};
    Data<Vec2> d_translationTex{this, "translationTex", Vec2(0, 0), "translation of the texture coordinates"};
    VisualPlacement placement_{this};
    Link<MechanicalState> l_state{this, "mstate", "state giving the vertices when the model has none of its own",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "topology giving the triangles (or tetrahedra) when none are written; default: the one "
                              "in context",
                              "Topology"};
    ScalarColoring coloring_{this, "tetrahedron", "tetrahedra"};
    Data<bool> d_lighting{this, "lighting", true,
                          "shade the surface; false: flat vertex colours (a colour map's values read exactly)"};
    Data<FilePath> d_filename{this, "filename", FilePath(),
                              "SOFA's mesh file read by the visual model itself: refused, use a loader"};
    OpenGLStateFields glState_{this};

    // Not a field named "normals": src="@loader" would make it follow the loader's normals.
    OglModel() { addAlias(d_normalsAttribute, "normals"); }

    void init(InitContext& ctx) override {
        if (d_filename.isSet())
            throw ComponentError(
                "filename: flexgraph's OglModel reads no mesh file itself (SOFA deprecates it too): "
                "use <MeshOBJLoader name=\"loader\" filename=\"...\"/> and <OglModel src=\"@loader\"/>");
        placement_.init();
        readNormalsAttribute();
        own_ = given(d_position) || given(d_vertices);
        if (own_)
            initOwnVertices(ctx, given(d_position) ? d_position.value() : d_vertices.value());
        else if (std::vector<Vec3> mapped = verticesFromMapping(ctx); !mapped.empty())
            initMappedVertices(ctx, std::move(mapped));
        else
            initStateVertices(ctx);
        initTexture(ctx);
        initShading(ctx);
        glState_.report(ctx, *this);
    }

    void draw(RenderScene& scene) const override {
        const std::vector<Vec3> points = own_ ? current_ : state_->centers();
        if (points.size() != vertexCount_)
            throw ComponentError("the state '" + state_->path() + "' has " + std::to_string(points.size()) +
                                 " points; the model was made for " + std::to_string(vertexCount_));
        const auto [values, range] = coloring_.prepare(scene);
        drawEdges(scene, points);
        if (triangles_.empty())
            return; // lines only
        SurfaceMesh& mesh = scene.addMesh();
        mesh.lit = d_lighting.value();
        mesh.material = material_;
        mesh.texture = texture_;
        mesh.texcoords = texcoords_;
        for (std::size_t i = 0; i < points.size(); ++i)
            mesh.addVertex(points[i], Vec3::UnitZ(), values.empty() ? color_ : coloring_.color(values[i], range));
        for (const Triangle& t : triangles_)
            mesh.addTriangle(t[0], t[1], t[2]);
        if (!d_updateNormals.value() && !normals_.empty()) {
            for (std::size_t i = 0; i < normals_.size(); ++i)
                mesh.normals[i] = normals_[i].cast<float>();
        } else {
            mesh.computeNormals();
        }
    }

    /// Lines as tubes a little thicker than a pixel at the model's scale.
    void drawEdges(RenderScene& scene, const std::vector<Vec3>& points) const {
        if (edges_.empty())
            return;
        Eigen::AlignedBox3d box;
        for (const Vec3& p : points)
            box.extend(p);
        const double radius = std::max(0.002 * box.diagonal().norm(), 1e-9);
        for (const Edge& e : edges_)
            scene.addLine(points[e[0]], points[e[1]], radius, color_);
    }

    // MappingOutput: the model's own vertices.
    StateKind mappedKind() const override { return StateKind::Vec3; }
    int mappedSize() const override {
        requireOwnVertices();
        return static_cast<int>(positionVertex_.empty() ? rest_.size() : positionVertex_.size());
    }
    void writeMappedRest(double* coords) const override {
        requireOwnVertices();
        if (positionVertex_.empty()) {
            for (std::size_t i = 0; i < rest_.size(); ++i)
                Vec3Types::write(rest_[i], coords + 3 * i);
            return;
        }
        for (std::size_t p = 0; p < positionVertex_.size(); ++p)
            Vec3Types::write(rest_[positionVertex_[p]], coords + 3 * p);
    }
    void readMapped(const double* coords) override {
        requireOwnVertices();
        const std::vector<Index>& position = d_vertPosIdx.value();
        for (std::size_t i = 0; i < current_.size(); ++i)
            current_[i] = Vec3Types::read(coords + 3 * (position.empty() ? i : std::size_t(position[i])));
    }
    const Component& mappedComponent() const override { return *this; }

private:
    void requireOwnVertices() const {
        if (!own_)
            throw ComponentError("the OglModel '" + path() +
                                 "' has no vertices of its own (it draws the state in context): give it "
                                 "src=\"@loader\" or position to be a mapping's output");
    }

    /// SOFA's OglModel with no vertices under a mapping (IdentityMapping
    /// output="@Visual") takes as many as the mapping gives it: its input's
    /// rest points. None when no mapping of this node writes into it.
    std::vector<Vec3> verticesFromMapping(InitContext& ctx) const {
        Mapping* mapping = mappingInto(*node(), *this);
        std::vector<double> coords;
        if (mapping == nullptr || !mapping->initialOutput(ctx, StateKind::Vec3, coords))
            return {};
        std::vector<Vec3> points(coords.size() / 3);
        for (std::size_t i = 0; i < points.size(); ++i)
            points[i] = Vec3Types::read(coords.data() + 3 * i);
        return points;
    }

    /// Vertices given by the mapping, faces from the fields or else from the
    /// topology in context (its boundary, for a volume), as SOFA's model
    /// follows its context's topology.
    void initMappedVertices(InitContext& ctx, std::vector<Vec3> points) {
        own_ = true;
        if (given(d_triangles) || given(d_quads) || d_edges.isSet()) {
            initOwnVertices(ctx, points);
            return;
        }
        Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        mappedSurface_ = OglModelFaces::stateSurface(topology);
        if (mappedSurface_.empty())
            throw ComponentError("the topology '" + topology.path() +
                                 "' has no triangles, quads or tetrahedra to draw");
        for (const Triangle& t : mappedSurface_)
            for (Index i : t)
                requireIndexBelow(i, points.size(), path(), "triangle vertex", "vertices its mapping gives");
        initOwnVertices(ctx, points);
    }

    void initOwnVertices(InitContext& ctx, const std::vector<Vec3>& points) {
        if (given(d_position) && given(d_vertices) && d_vertices.value() != points)
            throw ComponentError("vertices differ from position: SOFA's split vertices (vertPosIdx) are not "
                                 "supported; give position alone");
        if (points.empty())
            throw ComponentError(std::string(given(d_position) ? "position" : "vertices") +
                                 " is empty: the model has no vertices" +
                                 (l_src.get() != nullptr ? " (src=\"" + l_src.text() + "\" gave none)" : ""));
        vertexCount_ = points.size();
        initEdges();
        if (given(d_triangles) || given(d_quads))
            triangles_ = OglModelFaces::fromFields(d_triangles.value(), d_quads.value(), facesOrigin())
                             .drawnTriangles(vertexCount_, path(), !edges_.empty());
        else if (!mappedSurface_.empty())
            triangles_ = mappedSurface_;
        else if (edges_.empty())
            triangles_ = OglModelFaces::fromTopology(resolveDependency(ctx, *this, l_topology, "topology"))
                             .drawnTriangles(vertexCount_, path(), false);
        normals_ = initialNormals();
        rest_.clear();
        for (const Vec3& p : points)
            rest_.push_back(placement_.apply(p));
        for (Vec3& n : normals_)
            n = placement_.applyToNormal(n);
        current_ = rest_;
        coloring_.init(vertexCount_, {}, 3, {});
        initTexcoords();
        initPositionIndices();
    }

    /// With vertPosIdx, the first vertex of each position. A position that no
    /// vertex shows (an OBJ's interior point, in no face) is not drawn; for
    /// the mapping that writes the model it stands at vertex 0's rest, a
    /// point every mapping can place.
    void initPositionIndices() {
        positionVertex_.clear();
        const std::vector<Index>& position = d_vertPosIdx.value();
        if (position.empty())
            return;
        if (position.size() != rest_.size())
            throw ComponentError("vertPosIdx has " + std::to_string(position.size()) + " entries for " +
                                 std::to_string(rest_.size()) + " vertices: give one per vertex");
        // Each position is shown by a vertex: the largest index is below the vertex count.
        const Index largest = *std::max_element(position.begin(), position.end());
        if (largest >= position.size())
            throw ComponentError("vertPosIdx names position " + std::to_string(largest) + ", but " +
                                 std::to_string(position.size()) + " vertices can show positions 0 to " +
                                 std::to_string(position.size() - 1) + " only");
        constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
        std::vector<std::size_t> first(largest + 1, none);
        for (std::size_t v = 0; v < position.size(); ++v)
            if (first[position[v]] == none)
                first[position[v]] = v;
        for (std::size_t& v : first)
            if (v == none)
                v = 0;
        positionVertex_ = std::move(first);
    }

    /// Where the faces come from, for messages: src's when neither field is written.
    std::string facesOrigin() const {
        if (d_triangles.isSet() || d_quads.isSet() || l_src.get() == nullptr)
            return "the triangles and quads written";
        return "src=\"" + l_src.text() + "\" (a volume mesh? its surface needs a Tetra2TriangleTopologicalMapping)";
    }

    /// Edges count only when written (SOFA sets its edges not to follow src).
    void initEdges() {
        edges_ = d_edges.isSet() ? d_edges.value() : std::vector<Edge>{};
        for (std::size_t k = 0; k < edges_.size(); ++k)
            for (Index i : edges_[k])
                requireIndexBelow(i, vertexCount_, path(), "edge " + std::to_string(k) + "'s vertex", "vertices");
    }

    /// SOFA's `normals`: its flag useNormals, or (as some scenes write it) the normals themselves.
    void readNormalsAttribute() {
        useNormals_ = d_useNormals.value();
        writtenNormals_.clear();
        if (!d_normalsAttribute.isSet())
            return;
        const std::string& written = d_normalsAttribute.value();
        if (const std::optional<bool> flag = text::parseBool(text::trim(written))) {
            if (d_useNormals.isSet())
                throw ComponentError("'normals' (SOFA's old flag) and 'useNormals' are both written: give one");
            useNormals_ = *flag;
            return;
        }
        if (given(d_normal))
            throw ComponentError("'normals' (a list of normals) and 'normal' are both written: give one");
        writtenNormals_ = ValueTraits<std::vector<Vec3>>::parse(written);
    }

    /// The normals given (or src's "normals"), one per vertex or none.
    std::vector<Vec3> initialNormals() const {
        std::vector<Vec3> normals = given(d_normal) ? d_normal.value() : writtenNormals_;
        if (!given(d_normal) && writtenNormals_.empty() && useNormals_ && l_src.get() != nullptr)
            if (const auto* fromSource =
                    dynamic_cast<const Data<std::vector<Vec3>>*>(l_src.get()->findField("normals")))
                normals = fromSource->value();
        if (!normals.empty() && normals.size() != vertexCount_)
            throw ComponentError("normal has " + std::to_string(normals.size()) + " entries for " +
                                 std::to_string(vertexCount_) + " vertices");
        if (!d_updateNormals.value() && normals.empty())
            throw ComponentError("updateNormals is false but no normals are given (normal, or src's normals)");
        return normals;
    }

    void initStateVertices(InitContext& ctx) {
        if (placement_.given())
            throw ComponentError("translation, rotation and scale3d (and dx ... scale) place the model's own "
                                 "vertices, and this OglModel has none (it draws the state in context): give it "
                                 "src=\"@loader\" or position, or move the MechanicalObject instead");
        if (given(d_normal) || !writtenNormals_.empty() || !d_updateNormals.value())
            throw ComponentError("normal and updateNormals=\"false\" need the model's own vertices (src or position)");
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        if (!(state_->kind() == StateKind::Vec3 || state_->kind() == StateKind::Rigid3))
            throw ComponentError("the state " + state_->path() + " is " + stateTemplateName(state_->kind()) +
                                 ": a surface is drawn on 3-D points (Vec3d) or frame origins (Rigid3d)");
        vertexCount_ = pointCountOf(*state_);
        initEdges();
        if (given(d_triangles) || given(d_quads) || !edges_.empty()) {
            triangles_ = OglModelFaces::fromFields(d_triangles.value(), d_quads.value(), facesOrigin())
                             .drawnTriangles(vertexCount_, path(), !edges_.empty());
            coloring_.init(vertexCount_, {}, 4, {});
        } else {
            Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
            // A volume's container also lists its inner faces (as SOFA's do): draw only the boundary.
            triangles_ = OglModelFaces::stateSurface(topology);
            if (triangles_.empty())
                throw ComponentError("the topology '" + topology.path() +
                                     "' has no triangles, quads or tetrahedra to draw");
            for (const Triangle& t : triangles_)
                requireIndicesIn(t, *state_, "triangle vertex");
            initColoring(topology);
        }
        initTexcoords();
    }

    /// Per-tetrahedron fields are averaged to the corners by rest volume.
    void initColoring(const Topology& topology) {
        std::vector<Index> corners;
        std::vector<double> volumes;
        if (!coloring_.active()) {
            coloring_.init(0, corners, 4, volumes); // checks showColorBar alone
            return;
        }
        const std::vector<Vec3> rest = state_->restCenters();
        for (const Tetrahedron& t : topology.tetrahedra()) {
            for (Index i : t)
                requireIndexBelow(i, rest.size(), state_->path(), "tetrahedron vertex");
            corners.insert(corners.end(), t.begin(), t.end());
            const Vec3& a = rest[t[0]];
            volumes.push_back(std::abs((rest[t[1]] - a).dot((rest[t[2]] - a).cross(rest[t[3]] - a))) / 6);
        }
        coloring_.init(state_->size(), corners, 4, volumes);
    }

    void initTexcoords() {
        const std::vector<Vec2>& uv = d_texcoords.value();
        if (!uv.empty() && uv.size() != vertexCount_)
            throw ComponentError("texcoords has " + std::to_string(uv.size()) + " entries for " +
                                 std::to_string(vertexCount_) + " vertices: give one (u, v) per vertex");
        texcoords_.clear();
        const Vec2 scale = d_scaleTex.value(), shift = d_translationTex.value();
        for (const Vec2& t : uv)
            texcoords_.push_back(t.cwiseProduct(scale).cast<float>() + shift.cast<float>());
    }

    void initTexture(InitContext& ctx) {
        if (d_texture.value().text.empty())
            return;
        std::shared_ptr<const Image> image;
        try {
            image = std::make_shared<const Image>(readTextureFile(resolveFile(d_texture.value())));
        } catch (const std::runtime_error& e) {
            throw ComponentError(std::string("texturename: ") + e.what());
        }
        // SOFA binds the texture and points its texture coordinate array at a
        // buffer holding none (OglModel::internalDraw): undefined reads. Drawn
        // untextured instead, said.
        if (texcoords_.empty()) {
            ctx.diagnostics().notice(location(), path(),
                                     "texturename is given but there are no texcoords: drawn untextured, in its "
                                     "colour (give texcoords, or a loader whose file has texture coordinates)");
            return;
        }
        texture_ = std::move(image);
    }

    void initShading(InitContext& ctx) {
        const bool hasMaterial = !text::trim(d_material.value()).empty();
        if (hasMaterial && coloring_.active())
            throw ComponentError("material and colorField both colour the surface: give one");
        const ParsedColor color = *parseColorWithAlpha(d_color.value());
        float alpha = color.alpha;
        if (hasMaterial) {
            SofaMaterial m = parseMaterial(d_material.value());
            if (d_color.isSet())
                m.setColor(color); // SOFA's OglModel::setColor: the colour replaces the material's
            color_ = m.diffuseColor();
            material_ = m.shading();
            alpha = m.translucent() ? m.diffuse.color.alpha : 1.0f;
        } else {
            // A texture alone shows its own colours.
            color_ = texture_ && !d_color.isSet() ? RenderColor{1, 1, 1} : color.rgb;
        }
        if (alpha < 1)
            ctx.diagnostics().notice(location(), path(),
                                     "alpha " + text::formatDouble(std::round(1000.0 * alpha) / 1000) +
                                         " < 1: drawn opaque (flexgraph's renderer has no transparency)");
    }

    bool own_ = false;
    bool useNormals_ = true;
    std::vector<Vec3> writtenNormals_;
    std::size_t vertexCount_ = 0;
    const MechanicalState* state_ = nullptr;
    std::vector<Triangle> mappedSurface_; ///< faces from the context, for vertices a mapping gives
    std::vector<Triangle> triangles_;
    std::vector<Edge> edges_;
    std::vector<Vec3> rest_, current_, normals_;
    std::vector<std::size_t> positionVertex_; ///< with vertPosIdx: per position, its first vertex
    std::vector<Eigen::Vector2f> texcoords_;
    std::shared_ptr<const Image> texture_;
    RenderColor color_;
    std::optional<SurfaceMaterial> material_;
};

const bool registered = registerComponent<OglModel>(
    {.tag = "OglModel",
     .description = "SOFA's visual model: its own vertices (src=\"@loader\", followed through a mapping), or the "
                    "state in context with the triangles (or the boundary of the tetrahedra) of its topology",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
