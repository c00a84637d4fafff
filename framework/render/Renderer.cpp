#include "framework/render/Renderer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

// osmesa.h (with gl.h) first, then the core functions' prototypes from glext.h.
// clang-format off
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
// clang-format on

#include "framework/render/ColorBar.h"
#include "framework/render/OffscreenContext.h"
#include "framework/render/Shaders.h"

namespace flexgraph {

namespace {

GLuint compileShader(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == 0) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("renderer: shader compilation failed: ") + log);
    }
    return shader;
}

GLuint linkProgram(const char* vertexSource, const char* fragmentSource) {
    const GLuint vs = compileShader(GL_VERTEX_SHADER, vertexSource);
    const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragmentSource);
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok == 0) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("renderer: shader link failed: ") + log);
    }
    return program;
}

/// The ground: a square perpendicular to `up`, just under the scene's lowest point.
struct Ground {
    SurfaceMesh mesh;
    Vec3 origin, u, v;
    double cell = 1;
};

Ground makeGround(const Eigen::AlignedBox3d& box, const Vec3& upIn) {
    Ground g;
    const Vec3 up = upIn.normalized();
    const double radius = std::max(0.5 * box.diagonal().norm(), 1e-6);
    double lowest = INFINITY;
    for (int k = 0; k < 8; ++k)
        lowest = std::min(lowest, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)).dot(up));
    const Vec3 centre = box.center() + (lowest - 1e-3 * radius - box.center().dot(up)) * up;
    g.u = (std::abs(up.x()) < 0.9 ? Vec3(Vec3::UnitX()) : Vec3(Vec3::UnitY())).cross(up).normalized();
    g.v = up.cross(g.u);
    g.cell = std::pow(10.0, std::floor(std::log10(radius))) / 2; // a round size, 5 to 50 cells across the scene
    const double half = 4 * radius;
    g.origin = centre;
    const RenderColor grey{0.82f, 0.82f, 0.8f};
    const std::uint32_t a = g.mesh.addVertex(centre - half * g.u - half * g.v, up, grey);
    const std::uint32_t b = g.mesh.addVertex(centre + half * g.u - half * g.v, up, grey);
    const std::uint32_t c = g.mesh.addVertex(centre + half * g.u + half * g.v, up, grey);
    const std::uint32_t d = g.mesh.addVertex(centre - half * g.u + half * g.v, up, grey);
    g.mesh.addTriangle(a, b, c);
    g.mesh.addTriangle(a, c, d);
    return g;
}

/// The meshes with a material or a texture (SurfaceMesh::styled): one draw
/// call each, with its uniforms and texture, through the styled shaders. Kept
/// apart from the default pass so that scenes without them draw exactly as
/// before. Textures are uploaded once per image (keyed by the shared image,
/// held here so its address cannot be reused).
class StyledPass {
public:
    StyledPass()
        : program_(linkProgram(shaders::styledVertex, shaders::styledFragment)) {
        glGenVertexArrays(1, &vao_);
        glBindVertexArray(vao_);
        glGenBuffers(1, &vertexBuffer_);
        glGenBuffers(1, &indexBuffer_);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
        const auto stride = static_cast<GLsizei>(floatsPerVertex * sizeof(float));
        for (GLuint k = 0; k < 4; ++k) {
            glEnableVertexAttribArray(k);
            glVertexAttribPointer(k, k == 3 ? 2 : 3, GL_FLOAT, GL_FALSE, stride,
                                  reinterpret_cast<const void*>(3 * k * sizeof(float)));
        }
    }
    ~StyledPass() {
        for (const auto& [image, entry] : textures_)
            glDeleteTextures(1, &entry.second);
        glDeleteBuffers(1, &vertexBuffer_);
        glDeleteBuffers(1, &indexBuffer_);
        glDeleteVertexArrays(1, &vao_);
        glDeleteProgram(program_);
    }
    StyledPass(const StyledPass&) = delete;
    StyledPass& operator=(const StyledPass&) = delete;

    void draw(const std::vector<SurfaceMesh>& meshes, const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection) {
        glUseProgram(program_);
        glBindVertexArray(vao_);
        setMatrix("view", view);
        setMatrix("projection", projection);
        glUniform1i(location("image"), 0);
        for (const SurfaceMesh& mesh : meshes)
            if (mesh.styled() && !mesh.indices.empty())
                drawMesh(mesh);
    }

private:
    static constexpr int floatsPerVertex = 11; ///< position, normal, colour, texture coordinates

    GLint location(const char* name) const { return glGetUniformLocation(program_, name); }
    void setMatrix(const char* name, const Eigen::Matrix4d& m) {
        const Eigen::Matrix4f f = m.cast<float>();
        glUniformMatrix4fv(location(name), 1, GL_FALSE, f.data());
    }
    void setColor(const char* name, const RenderColor& c) { glUniform3f(location(name), c.r, c.g, c.b); }

    void drawMesh(const SurfaceMesh& mesh) {
        const bool textured = mesh.texture != nullptr && mesh.texcoords.size() == mesh.positions.size();
        vertices_.clear();
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const Eigen::Vector3f &p = mesh.positions[i], &n = mesh.normals[i];
            const RenderColor& c = mesh.colors[i];
            const Eigen::Vector2f uv = textured ? mesh.texcoords[i] : Eigen::Vector2f::Zero();
            vertices_.insert(vertices_.end(),
                             {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), c.r, c.g, c.b, uv.x(), uv.y()});
        }
        glUniform1i(location("lit"), mesh.lit ? 1 : 0);
        glUniform1i(location("textured"), textured ? 1 : 0);
        glUniform1i(location("material"), mesh.material ? 1 : 0);
        const SurfaceMaterial m = mesh.material.value_or(SurfaceMaterial{});
        setColor("ambientColor", m.ambient);
        setColor("specularColor", m.specular);
        setColor("emissiveColor", m.emissive);
        glUniform1f(location("shininess"), m.shininess);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, textured ? textureOf(mesh.texture) : 0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)), vertices_.data(),
                     GL_STREAM_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                     mesh.indices.data(), GL_STREAM_DRAW);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        glBindTexture(GL_TEXTURE_2D, 0);
    }

    /// The GL texture of an image, uploaded at its first use: rows flipped so
    /// that v = 0 is the image's bottom row, mipmapped, repeated outside [0, 1].
    GLuint textureOf(const std::shared_ptr<const Image>& image) {
        if (const auto it = textures_.find(image.get()); it != textures_.end())
            return it->second.second;
        std::vector<std::uint8_t> flipped(image->rgb.size());
        const std::size_t row = 3 * static_cast<std::size_t>(image->width);
        for (int y = 0; y < image->height; ++y)
            std::copy_n(&image->rgb[row * (image->height - 1 - y)], row, &flipped[row * y]);
        GLuint id = 0;
        glGenTextures(1, &id);
        glBindTexture(GL_TEXTURE_2D, id);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image->width, image->height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     flipped.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        textures_.emplace(image.get(), std::make_pair(image, id));
        return id;
    }

    GLuint program_ = 0, vao_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0;
    std::vector<float> vertices_;
    std::map<const Image*, std::pair<std::shared_ptr<const Image>, GLuint>> textures_;
};

} // namespace

struct Renderer::Impl {
    OffscreenContext context;
    int supersample = 1;
    int samples = 4; ///< MSAA samples per pixel (1: none)
    GLuint program = 0, vao = 0, vertexBuffer = 0, indexBuffer = 0;
    GLuint framebuffer = 0, colorBuffer = 0, depthBuffer = 0; ///< the multisampled target
    int targetWidth = 0, targetHeight = 0;
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    std::unique_ptr<ColorBarPainter> overlay; ///< made at the first colour bar (loads the font)
    std::unique_ptr<StyledPass> styled;       ///< made at the first mesh with a material or a texture

    /// Draws the meshes that are `lit` (or not) in one call: one upload of all
    /// their vertices and indices (offset per mesh).
    void draw(const std::vector<SurfaceMesh>& meshes, bool lit = true) {
        vertices.clear();
        indices.clear();
        for (const SurfaceMesh& mesh : meshes) {
            if (mesh.lit != lit || mesh.styled())
                continue;
            const auto offset = static_cast<std::uint32_t>(vertices.size() / 9);
            for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
                const RenderColor& c = mesh.colors[i];
                vertices.insert(vertices.end(),
                                {mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z(),
                                 mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z(), c.r, c.g, c.b});
            }
            for (std::uint32_t i : mesh.indices)
                indices.push_back(offset + i);
        }
        if (indices.empty())
            return;
        glUniform1i(glGetUniformLocation(program, "lit"), lit ? 1 : 0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                     GL_STREAM_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                     indices.data(), GL_STREAM_DRAW);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
    }

    void setMatrix(const char* name, const Eigen::Matrix4d& m) {
        const Eigen::Matrix4f f = m.cast<float>();
        glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, f.data()); // column-major, as Eigen
    }
    void setVector(const char* name, const Vec3& v) {
        glUniform3f(glGetUniformLocation(program, name), static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z()));
    }

    /// Binds the multisampled framebuffer of the given size (made or resized as needed).
    void bindTarget(int width, int height) {
        if (samples <= 1) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            return;
        }
        if (framebuffer == 0) {
            glGenFramebuffers(1, &framebuffer);
            glGenRenderbuffers(1, &colorBuffer);
            glGenRenderbuffers(1, &depthBuffer);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        if (width != targetWidth || height != targetHeight) {
            glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
            glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer);
            if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                throw std::runtime_error("renderer: the multisampled framebuffer is incomplete");
            targetWidth = width;
            targetHeight = height;
        }
    }

    /// Resolves the multisampled target into OSMesa's buffer.
    void resolveTarget(int width, int height) {
        if (samples <= 1)
            return;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    Image downsample(int width, int height, int s) const {
        Image image{width, height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(width) * height)};
        const std::vector<std::uint8_t>& src = context.pixels();
        const int bufferWidth = context.width(), bufferHeight = context.height();
        const int samples = s * s;
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                int sum[3] = {0, 0, 0};
                for (int dy = 0; dy < s; ++dy) {
                    // OSMesa's first row is the bottom one; images go from the top.
                    const int row = bufferHeight - 1 - (y * s + dy);
                    const std::uint8_t* p = &src[4 * (static_cast<std::size_t>(row) * bufferWidth + x * s)];
                    for (int dx = 0; dx < s; ++dx, p += 4)
                        for (int k = 0; k < 3; ++k)
                            sum[k] += p[k];
                }
                std::uint8_t* out = &image.rgb[3 * (static_cast<std::size_t>(y) * width + x)];
                for (int k = 0; k < 3; ++k)
                    out[k] = static_cast<std::uint8_t>((sum[k] + samples / 2) / samples);
            }
        }
        return image;
    }
};

Renderer::Renderer(int supersample, int samples)
    : impl_(std::make_unique<Impl>()) {
    if (supersample < 1 || supersample > 4)
        throw std::invalid_argument("renderer: supersample must be 1 to 4");
    if (samples != 1 && samples != 2 && samples != 4 && samples != 8)
        throw std::invalid_argument("renderer: samples must be 1, 2, 4 or 8");
    impl_->supersample = supersample;
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    impl_->samples = std::min(samples, static_cast<int>(maxSamples));
    impl_->program = linkProgram(shaders::vertex, shaders::fragment);
    glGenVertexArrays(1, &impl_->vao);
    glBindVertexArray(impl_->vao);
    glGenBuffers(1, &impl_->vertexBuffer);
    glGenBuffers(1, &impl_->indexBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, impl_->vertexBuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl_->indexBuffer);
    const auto stride = static_cast<GLsizei>(9 * sizeof(float));
    for (GLuint k = 0; k < 3; ++k) {
        glEnableVertexAttribArray(k);
        glVertexAttribPointer(k, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * k * sizeof(float)));
    }
}

Renderer::~Renderer() {
    if (impl_->framebuffer != 0) {
        glDeleteFramebuffers(1, &impl_->framebuffer);
        glDeleteRenderbuffers(1, &impl_->colorBuffer);
        glDeleteRenderbuffers(1, &impl_->depthBuffer);
    }
    glDeleteBuffers(1, &impl_->vertexBuffer);
    glDeleteBuffers(1, &impl_->indexBuffer);
    glDeleteVertexArrays(1, &impl_->vao);
    glDeleteProgram(impl_->program);
}

const std::string& Renderer::description() const {
    return impl_->context.description();
}

Image Renderer::render(const RenderScene& scene, const CameraView& view) {
    if (const std::string why = viewProblem(view); !why.empty())
        throw std::invalid_argument("camera: " + why);
    Impl& r = *impl_;
    int s = r.supersample;
    while (s > 1 && std::max(view.width, view.height) * s > r.context.maxSide())
        --s;
    r.context.resize(view.width * s, view.height * s);
    r.bindTarget(view.width * s, view.height * s);
    glViewport(0, 0, view.width * s, view.height * s);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);

    Eigen::AlignedBox3d box = scene.bounds();
    if (box.isEmpty())
        box.extend(view.lookAt);
    Ground ground = makeGround(box, scene.up);
    if (scene.ground)
        box.extend(ground.mesh.positions[0].cast<double>()).extend(ground.mesh.positions[2].cast<double>());
    // Depth range: the bounding sphere seen from the eye.
    const double radius = std::max(0.5 * box.diagonal().norm(), 1e-6);
    const double distance = (box.center() - view.position).norm();
    const double far = distance + radius;
    const double near = std::max(distance - radius, far * 1e-4);

    glUseProgram(r.program);
    glBindVertexArray(r.vao);
    r.setMatrix("view", viewMatrix(view));
    r.setMatrix("projection", projectionMatrix(view, near, far));
    glUniform1i(glGetUniformLocation(r.program, "ground"), 0);
    r.draw(scene.meshes);
    r.draw(scene.meshes, false);
    if (std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const SurfaceMesh& m) { return m.styled(); })) {
        if (!r.styled)
            r.styled = std::make_unique<StyledPass>();
        r.styled->draw(scene.meshes, viewMatrix(view), projectionMatrix(view, near, far));
        glUseProgram(r.program);
        glBindVertexArray(r.vao);
    }
    if (scene.ground) {
        glUniform1i(glGetUniformLocation(r.program, "ground"), 1);
        r.setVector("groundOrigin", ground.origin);
        r.setVector("groundU", ground.u);
        r.setVector("groundV", ground.v);
        glUniform1f(glGetUniformLocation(r.program, "groundCell"), static_cast<float>(ground.cell));
        r.draw({ground.mesh});
    }
    r.resolveTarget(view.width * s, view.height * s);
    glFinish();
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        throw std::runtime_error("renderer: OpenGL error " + std::to_string(error));
    Image image = r.downsample(view.width, view.height, s);
    if (!scene.colorBars.empty()) {
        if (!r.overlay)
            r.overlay = std::make_unique<ColorBarPainter>();
        r.overlay->paint(image, scene.colorBars);
    }
    return image;
}

} // namespace flexgraph
