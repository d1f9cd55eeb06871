#pragma once

#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace grabcut3d::viewer {

/// Both views' words over the picture: `status` at the bottom left, `help` hanging from the top
/// left (place it with SetDisplayPosition(10, height - 10) as the window's size changes), white
/// Courier on a translucent black band, added to `renderer`.
void addTextOverlays(vtkRenderer* renderer, vtkTextActor* status, vtkTextActor* help);

}  // namespace grabcut3d::viewer
