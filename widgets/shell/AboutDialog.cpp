#include "widgets/shell/AboutDialog.hpp"

#include <vtkVersion.h>

#include <QMessageBox>
#include <QObject>

#include "common/Version.hpp"

namespace weldcell::widgets {

QString aboutText() {
  return QObject::tr("<h3>WeldCell %1</h3>"
                     "<p>Offline programming for robotic welding of tubular T, Y and K joints: "
                     "real-to-virtual mapping of the workpiece, torch goals, collision-free "
                     "transitions, preview and export to the controller.</p>"
                     "<p>Build %2</p>"
                     "<table>"
                     "<tr><td>Qt</td><td>%3</td></tr>"
                     "<tr><td>VTK</td><td>%4</td></tr>"
                     "<tr><td>PCL</td><td>%5</td></tr>"
                     "<tr><td>OMPL</td><td>%6</td></tr>"
                     "<tr><td>FCL</td><td>%7</td></tr>"
                     "<tr><td>OpenCASCADE</td><td>%8</td></tr>"
                     "<tr><td>Eigen</td><td>%9</td></tr>"
                     "<tr><td>tinyxml2</td><td>%10</td></tr>"
                     "</table><p>Licensed under the BSD 3-Clause licence.</p>")
      .arg(kVersion, kGitDescribe, qVersion(), vtkVersion::GetVTKVersion(), kPclVersion, kOmplVersion, kFclVersion,
           kOpenCascadeVersion, kEigenVersion, kTinyXml2Version);
}

void showAboutDialog(QWidget* parent) { QMessageBox::about(parent, QObject::tr("About WeldCell"), aboutText()); }

}  // namespace weldcell::widgets
