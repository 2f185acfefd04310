#include "vtkISPH2OSMesaRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtkRendererCollection.h"

// osmesa.h brings GL/gl.h; VTK's headers above include no GL header, so there is no clash
// with GLEW's.
#include <GL/osmesa.h>

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkISPH2OSMesaRenderWindow);

struct vtkISPH2OSMesaRenderWindow::vtkInternals
{
  OSMesaContext Context = nullptr;
  // The colour buffer OSMesa renders the default framebuffer into. VTK draws into its own
  // framebuffer objects and only blits here, but OSMesaMakeCurrent needs a buffer of the
  // window's size.
  std::vector<unsigned char> Buffer;
  int BufferSize[2] = { 0, 0 };
  bool CreationFailed = false;
  std::string Renderer;
};

namespace
{
// The attributes VTK's own vtkOSOpenGLRenderWindow asks for, with a stencil buffer
// (ParaView's hidden-line and selection passes use one) and 24-bit depth.
OSMesaContext isph2CreateContext()
{
  using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
  // Looked up rather than called: a libOSMesa older than 11.2 lacks it, and then the plain
  // OSMesaCreateContextExt gives a compatibility context that VTK rejects anyway.
  auto create =
    reinterpret_cast<CreateContextAttribs>(OSMesaGetProcAddress("OSMesaCreateContextAttribs"));
  if (create)
  {
    static const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
      OSMESA_STENCIL_BITS, 8, OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
    if (OSMesaContext context = create(attributes, nullptr))
    {
      return context;
    }
  }
  return OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
}
} // namespace

//------------------------------------------------------------------------------
vtkISPH2OSMesaRenderWindow::vtkISPH2OSMesaRenderWindow()
  : Internals(new vtkInternals)
{
  // Always off-screen: there is no window to show, and a hidden window makes VTK skip the
  // blit to the default framebuffer that nobody looks at.
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  this->ScreenSize[0] = 8192;
  this->ScreenSize[1] = 8192;
  this->SetWindowName("isph2 (OSMesa)");
}

//------------------------------------------------------------------------------
vtkISPH2OSMesaRenderWindow::~vtkISPH2OSMesaRenderWindow()
{
  // Here, not only in the base destructor: by then this class's Finalize is no longer the
  // one called, and the context would be gone before VTK released its objects.
  this->Finalize();
  vtkRenderer* renderer;
  vtkCollectionSimpleIterator it;
  this->Renderers->InitTraversal(it);
  while ((renderer = this->Renderers->GetNextRenderer(it)))
  {
    renderer->SetRenderWindow(nullptr);
  }
}

//------------------------------------------------------------------------------
bool vtkISPH2OSMesaRenderWindow::EnsureContext()
{
  if (this->Internals->Context)
  {
    return true;
  }
  if (this->Internals->CreationFailed)
  {
    return false; // said once already
  }
  this->Internals->Context = isph2CreateContext();
  if (!this->Internals->Context)
  {
    this->Internals->CreationFailed = true;
    vtkErrorMacro("OSMesa could not create an OpenGL context (libOSMesa from Mesa 11.2 or "
                  "later with llvmpipe is needed)");
    return false;
  }
  // A new context: VTK must run its GL initialisation (GLEW, state cache) again.
  this->Initialized = false;
  this->OwnContext = 1;
  return true;
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::Initialize()
{
  if (this->EnsureContext())
  {
    this->MakeCurrent();
    if (!this->Initialized)
    {
      this->OpenGLInit();
    }
    this->Mapped = 1;
  }
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::OpenGLInit()
{
  if (!this->EnsureContext())
  {
    return;
  }
  this->MakeCurrent();
  this->Superclass::OpenGLInit();
  this->Mapped = 1;
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::Finalize()
{
  vtkInternals& in = *this->Internals;
  if (!in.Context)
  {
    return;
  }
  // VTK deletes its buffers, textures and shaders through GL calls, which need the context.
  this->MakeCurrent();
  this->ReleaseGraphicsResources(this);
  if (OSMesaGetCurrentContext() == in.Context)
  {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(in.Context);
  in.Context = nullptr;
  in.Buffer.clear();
  in.Buffer.shrink_to_fit();
  in.BufferSize[0] = in.BufferSize[1] = 0;
  this->Initialized = false;
  this->Mapped = 0;
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::MakeCurrent()
{
  vtkInternals& in = *this->Internals;
  if (!in.Context)
  {
    return;
  }
  const int width = std::max(this->Size[0], 1);
  const int height = std::max(this->Size[1], 1);
  const bool resized = width != in.BufferSize[0] || height != in.BufferSize[1];
  if (resized)
  {
    in.Buffer.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
    in.BufferSize[0] = width;
    in.BufferSize[1] = height;
  }
  else if (OSMesaGetCurrentContext() == in.Context)
  {
    return; // already bound to this buffer: rebinding every call would cost a little
  }
  if (!OSMesaMakeCurrent(in.Context, in.Buffer.data(), GL_UNSIGNED_BYTE, width, height))
  {
    vtkErrorMacro("OSMesaMakeCurrent failed for a " << width << " x " << height << " buffer");
    return;
  }
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::ReleaseCurrent()
{
  if (this->Internals->Context && OSMesaGetCurrentContext() == this->Internals->Context)
  {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
}

//------------------------------------------------------------------------------
bool vtkISPH2OSMesaRenderWindow::IsCurrent()
{
  return this->Internals->Context && OSMesaGetCurrentContext() == this->Internals->Context;
}

//------------------------------------------------------------------------------
int vtkISPH2OSMesaRenderWindow::SupportsOpenGL()
{
  if (!this->EnsureContext())
  {
    return 0;
  }
  this->MakeCurrent();
  GLint major = 0;
  GLint minor = 0;
  // GL_MAJOR_VERSION needs a 3.0 context; an older one leaves the values at 0.
  glGetIntegerv(0x821B /* GL_MAJOR_VERSION */, &major);
  glGetIntegerv(0x821C /* GL_MINOR_VERSION */, &minor);
  return (major > 3 || (major == 3 && minor >= 2)) ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkISPH2OSMesaRenderWindow::IsDirect()
{
  return 0;
}

//------------------------------------------------------------------------------
int* vtkISPH2OSMesaRenderWindow::GetScreenSize()
{
  return this->ScreenSize;
}

//------------------------------------------------------------------------------
const char* vtkISPH2OSMesaRenderWindow::GetRendererString()
{
  vtkInternals& in = *this->Internals;
  if (in.Renderer.empty() && in.Context)
  {
    this->MakeCurrent();
    const GLubyte* renderer = glGetString(GL_RENDERER);
    const GLubyte* version = glGetString(GL_VERSION);
    if (renderer && version)
    {
      in.Renderer = std::string(reinterpret_cast<const char*>(renderer)) + ", OpenGL " +
        reinterpret_cast<const char*>(version);
    }
  }
  return in.Renderer.c_str();
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& in = *this->Internals;
  os << indent << "OSMesaContext: " << static_cast<const void*>(in.Context) << "\n";
  os << indent << "BufferSize: " << in.BufferSize[0] << " x " << in.BufferSize[1] << "\n";
  os << indent << "Renderer: " << (in.Renderer.empty() ? "(none yet)" : in.Renderer) << "\n";
}
