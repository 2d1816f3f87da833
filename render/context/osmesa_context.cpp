#include "render/context/osmesa_context.h"

#include <vector>

#include <GL/osmesa.h>

namespace dovetail {
namespace {

class OSMesaGLContext : public GLContext {
public:
    explicit OSMesaGLContext(OSMesaContext context) : context_(context), buffer_(4 * 4 * 4) {}
    ~OSMesaGLContext() override { OSMesaDestroyContext(context_); }
    void makeCurrent() override {
        // A 4x4 default framebuffer: all real rendering goes to Dovetail's own FBOs.
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4))
            throw BackendError("osmesa: cannot make the context current");
    }
    bool headless() const override { return true; }
    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    }
    std::string backendName() const override { return "osmesa"; }

private:
    OSMesaContext context_;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GLContext> createOSMesaContext() {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 4,
                              OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw BackendError("osmesa: cannot create an OpenGL 4.5 core context");
    auto result = std::make_unique<OSMesaGLContext>(context);
    result->makeCurrent();
    return result;
}

}  // namespace dovetail
