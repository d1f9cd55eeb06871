#include "event_log.h"

#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>

#include "grabcut3d/io/mesh_io.h"

namespace grabcut3d::viewer {

void replayEventLog(vtkRenderWindowInteractor* interactor, const std::string& path) {
  vtkNew<vtkInteractorEventRecorder> player;
  player->SetInteractor(interactor);
  player->SetFileName(path.c_str());
  player->Play();
  player->SetInteractor(nullptr);
}

void recordSession(vtkRenderWindowInteractor* interactor, const std::string& path) {
  writeFileAtomically(path, [&](const std::string& temporary_path) {
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(interactor);
    recorder->SetFileName(temporary_path.c_str());
    recorder->On();
    recorder->Record();
    interactor->Start();
    recorder->Stop();
    recorder->Off();
    recorder->SetInteractor(nullptr);
  });
}

}  // namespace grabcut3d::viewer
