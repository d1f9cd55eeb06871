#include "text_overlay.h"

#include <vtkTextProperty.h>

namespace grabcut3d::viewer {

void addTextOverlays(vtkRenderer* renderer, vtkTextActor* status, vtkTextActor* help) {
  for (vtkTextActor* text : {status, help}) {
    text->GetTextProperty()->SetFontSize(13);
    text->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    text->GetTextProperty()->SetFontFamilyToCourier();
    text->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
    text->GetTextProperty()->SetBackgroundOpacity(0.55);
    renderer->AddActor2D(text);
  }
  status->SetDisplayPosition(10, 10);
  help->GetTextProperty()->SetVerticalJustificationToTop();
}

}  // namespace grabcut3d::viewer
