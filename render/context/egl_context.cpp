#include "render/context/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace dovetail {
namespace {

class EGLGLContext : public GLContext {
public:
    EGLGLContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
    ~EGLGLContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw BackendError("egl: cannot make the context current");
    }
    bool headless() const override { return true; }
    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(eglGetProcAddress(name));
    }
    std::string backendName() const override { return "egl"; }

private:
    EGLDisplay display_;
    EGLContext context_;
};

EGLDisplay openDisplay() {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto platformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (queryDevices && platformDisplay) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (queryDevices(8, devices, &count) && count > 0) {
            EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
        }
    }
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
    return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<GLContext> createEGLContext() {
    EGLDisplay display = openDisplay();
    if (display == EGL_NO_DISPLAY) throw BackendError("egl: no display or device could be initialised");
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count < 1) {
        eglTerminate(display);
        throw BackendError("egl: no OpenGL-capable config");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        throw BackendError("egl: the OpenGL API is not available");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) {
        eglTerminate(display);
        throw BackendError("egl: cannot create an OpenGL 4.5 core context");
    }
    auto result = std::make_unique<EGLGLContext>(display, context);
    result->makeCurrent();
    return result;
}

}  // namespace dovetail
