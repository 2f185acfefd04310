// The GLX shim: lets VTK's GLEW initialise under an OSMesa context.
//
// ParaView's VTK is built with GLEW for GLX. glewInit() resolves every OpenGL function
// with glXGetProcAddressARB and then insists on a current GLX display
// (GLEW_ERROR_NO_GLX_DISPLAY otherwise), which an OSMesa context does not have. This file
// exports, from the ISPH2Rendering library, the few GLX entry points GLEW uses; loaded
// ahead of libGLX (LD_PRELOAD, or linked before VTK), they win the symbol lookup:
//   - glXGetProcAddress(ARB): gl* names go to OSMesaGetProcAddress, so GLEW's function
//     pointers are OSMesa's; glX* names GLEW asks for (it fetches even
//     glXGetCurrentDisplay this way) get the fakes below; other glX* names get null, which
//     GLEW reads as "extension absent".
//   - glXGetCurrentDisplay: a non-null dummy display while an OSMesa context is current.
//   - glXGetCurrentContext/glXGetCurrentDrawable: the OSMesa context / a dummy drawable.
//   - glXQueryVersion: GLX 1.4; glXGetClientString/glXQueryExtensionsString: "" (no GLX
//     extensions), so GLEW never calls into the dummy display.
// Nothing here is ever called by a process that renders through X: the launchers only
// preload the library when they do not use Xvfb.
//
// GL/glx.h is deliberately not included: its declarations use X types (Display, Bool,
// GLXDrawable) that would drag Xlib in, and only the ABI matters (pointers and ints).

#include <GL/osmesa.h>

#include <cstring>

#define ISPH2_GLX_EXPORT extern "C" __attribute__((visibility("default")))

namespace
{
using isph2Proc = void (*)();

// Stands in for an Xlib Display. Zero-filled and larger than Xlib's private struct, so
// that the DefaultScreen() macro GLEW applies to it reads 0 instead of faulting.
alignas(64) unsigned char isph2FakeDisplay[4096];

bool isph2OSMesaCurrent()
{
  return OSMesaGetCurrentContext() != nullptr;
}
} // namespace

ISPH2_GLX_EXPORT void* glXGetCurrentDisplay()
{
  return isph2OSMesaCurrent() ? static_cast<void*>(isph2FakeDisplay) : nullptr;
}

ISPH2_GLX_EXPORT void* glXGetCurrentContext()
{
  return static_cast<void*>(OSMesaGetCurrentContext());
}

ISPH2_GLX_EXPORT unsigned long glXGetCurrentDrawable()
{
  return isph2OSMesaCurrent() ? 1UL : 0UL;
}

ISPH2_GLX_EXPORT int glXQueryVersion(void* /*display*/, int* major, int* minor)
{
  if (major)
  {
    *major = 1;
  }
  if (minor)
  {
    *minor = 4;
  }
  return 1;
}

ISPH2_GLX_EXPORT const char* glXGetClientString(void* /*display*/, int /*name*/)
{
  return "";
}

ISPH2_GLX_EXPORT const char* glXQueryExtensionsString(void* /*display*/, int /*screen*/)
{
  return "";
}

ISPH2_GLX_EXPORT const char* glXQueryServerString(void* /*display*/, int /*screen*/,
  int /*name*/)
{
  return "";
}

ISPH2_GLX_EXPORT isph2Proc glXGetProcAddressARB(const unsigned char* procName)
{
  const char* name = reinterpret_cast<const char*>(procName);
  if (!name)
  {
    return nullptr;
  }
  if (std::strncmp(name, "glX", 3) == 0)
  {
    struct Entry
    {
      const char* Name;
      isph2Proc Function;
    };
    static const Entry fakes[] = {
      { "glXGetCurrentDisplay", reinterpret_cast<isph2Proc>(&glXGetCurrentDisplay) },
      { "glXGetCurrentContext", reinterpret_cast<isph2Proc>(&glXGetCurrentContext) },
      { "glXGetCurrentDrawable", reinterpret_cast<isph2Proc>(&glXGetCurrentDrawable) },
      { "glXQueryVersion", reinterpret_cast<isph2Proc>(&glXQueryVersion) },
      { "glXGetClientString", reinterpret_cast<isph2Proc>(&glXGetClientString) },
      { "glXQueryExtensionsString", reinterpret_cast<isph2Proc>(&glXQueryExtensionsString) },
      { "glXQueryServerString", reinterpret_cast<isph2Proc>(&glXQueryServerString) },
      { "glXGetProcAddress", reinterpret_cast<isph2Proc>(&glXGetProcAddressARB) },
      { "glXGetProcAddressARB", reinterpret_cast<isph2Proc>(&glXGetProcAddressARB) },
    };
    for (const Entry& fake : fakes)
    {
      if (std::strcmp(name, fake.Name) == 0)
      {
        return fake.Function;
      }
    }
    return nullptr;
  }
  return reinterpret_cast<isph2Proc>(OSMesaGetProcAddress(name));
}

ISPH2_GLX_EXPORT isph2Proc glXGetProcAddress(const unsigned char* procName)
{
  return glXGetProcAddressARB(procName);
}
