// weldcell: the GUI entry point. Sets up the OpenGL format VTK needs, translations and
// settings, opens the main window and the project named on the command line.
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <QTranslator>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "common/DataPaths.hpp"
#include "common/Version.hpp"
#include "widgets/clouds/CloudPanel.hpp"
#include "widgets/flow/FlowDocks.hpp"
#include "widgets/flow/WeldDocks.hpp"
#include "widgets/planning/PlanningPanel.hpp"
#include "widgets/registration/CropBoxEditor.hpp"
#include "widgets/registration/RegistrationPanel.hpp"
#include "widgets/shell/Appearance.hpp"
#include "widgets/shell/MainWindow.hpp"
#include "widgets/shell/Translations.hpp"
#include "widgets/timeline/TimelinePanel.hpp"
#include "widgets/viewport/FpsBenchmark.hpp"
#include "widgets/viewport/Viewport.hpp"
#include "widgets/weld/WeldWorkbench.hpp"

namespace {

/// The options of the GUI; parsed by the same parser with or without a display.
struct GuiOptions {
  QCommandLineOption screenshot{"screenshot", "Render, save the view to FILE (PNG) and quit", "FILE"};
  QCommandLineOption language{"language", "User-interface language (en, de); default: system or setting", "LANG"};
  QCommandLineOption benchmark{"benchmark-fps",
                               "Orbit the view N frames with a point cloud of the cell's virtual sensors in it, "
                               "print frames per second and quit",
                               "N"};
  QCommandLineOption benchmarkPoints{"benchmark-points", "Points of the --benchmark-fps cloud (default 1000000)", "M",
                                     "1000000"};
  QCommandLineOption screenshotWindow{"screenshot-window", "With --screenshot: save the whole window, not only the view"};
  QCommandLineOption registration{"registration", "Open on the registration dock, the crop box and its 3D handles shown"};
  QCommandLineOption planAtStart{"plan", "Plan the whole sequence (home -> goal 1 -> ... -> home) once the project is open"};
  QCommandLineOption programAtStart{"program",
                                    "Plan the weld program once the project is open (a --screenshot waits for it)"};
  QCommandLineOption sectionAtStart{"section", "Show weld section ID: its procedure and its optimisation map", "ID"};
  QCommandLineOption demo{"demo", "Open the bundled TKY demo cell (projects/tky-demo in the data folder)"};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription("WeldCell: offline programming for robotic welding of tubular joints");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("project", "A .wcell project file to open");
    for (const auto* o : {&demo, &screenshot, &screenshotWindow, &registration, &language, &benchmark,
                          &benchmarkPoints, &planAtStart, &programAtStart, &sectionAtStart})
      parser.addOption(*o);
  }
};

void setApplicationNames() {
  QCoreApplication::setApplicationName("WeldCell");
  QCoreApplication::setOrganizationName("WeldCell");
  QCoreApplication::setApplicationVersion(weldcell::kVersion);
}

bool envSet(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0';
}

/// True when the GUI has no display to open: no X11 or Wayland display and no platform chosen
/// (QT_QPA_PLATFORM or -platform, e.g. offscreen or vnc) that needs none.
bool noDisplay(int argc, char** argv) {
#if defined(Q_OS_LINUX) || defined(Q_OS_FREEBSD)
  if (envSet("DISPLAY") || envSet("WAYLAND_DISPLAY") || envSet("QT_QPA_PLATFORM")) return false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-platform") == 0 || std::strcmp(argv[i], "--platform") == 0) return false;
  return true;
#else
  (void)argc;
  (void)argv;
  return false;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace weldcell::widgets;
  const GuiOptions options;
  if (noDisplay(argc, argv)) {
    // --help, --version and usage errors need no window: answer them without a platform plugin
    QCoreApplication core(argc, argv);
    setApplicationNames();
    QCommandLineParser parser;
    options.addTo(parser);
    parser.process(core);  // prints help/version or the usage error and exits
    std::cerr << "weldcell: no display (DISPLAY/WAYLAND_DISPLAY unset): run under a desktop session or "
                 "xvfb-run, or use weldcell-cli\n";
    return 1;
  }

  QSurfaceFormat::setDefaultFormat(Viewport::defaultFormat());  // before the QApplication
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  setApplicationNames();

  QCommandLineParser parser;
  options.addTo(parser);
  parser.process(app);
  const auto& [screenshot, language, benchmark, benchmarkPoints, screenshotWindow, registration, planAtStart,
               programAtStart, sectionAtStart, demo] = options;
  QGuiApplication::setDesktopFileName("weldcell");            // weldcell.desktop: the window's name on Wayland
  QApplication::setWindowIcon(QIcon::fromTheme("weldcell"));  // installed: share/icons/hicolor

  QString projectFile = parser.positionalArguments().value(0);
  if (projectFile.isEmpty() && parser.isSet(demo)) {
    const auto file = weldcell::demoProjectFile();
    if (!file) {
      std::cerr << "weldcell: --demo: " << file.error().message << '\n';
      return 1;
    }
    projectFile = QString::fromStdString(file->string());
  }

  installTranslations(app, parser.value(language));
  applyDarkPalette(darkPaletteSetting());

  MainWindow window;
  window.show();
  if (!projectFile.isEmpty() && !window.openProject(projectFile, parser.isSet(screenshot))) {
    if (parser.isSet(screenshot)) {
      std::cerr << "weldcell: cannot open " << projectFile.toStdString() << '\n';
      return 1;
    }
  }
  if (parser.isSet(registration)) {
    if (auto* dock = window.findChild<QDockWidget*>("RegistrationDock")) dock->raise();
    if (auto* panel = window.findChild<RegistrationPanel*>()) panel->cropEditor()->setShown(true);
  }
  if (parser.isSet(planAtStart) && window.cellModel()) {
    // show the robot part-way along the result, as a preview would
    QObject::connect(window.flowDocks()->planning(), &PlanningPanel::pathPlanned, &window,
                     [&window](const std::shared_ptr<const PlannedPath>& path) {
                       if (path && path->hasTrajectory()) window.flowDocks()->timeline()->setTime(0.4 * path->trajectory().duration());
                     });
    window.flowDocks()->planning()->planSequence();
  }
  if (parser.isSet(sectionAtStart) && window.cellModel()) {
    auto* workbench = window.weldDocks()->workbench();
    if (workbench->sectionIndex(parser.value(sectionAtStart).toStdString()) < 0) {
      std::cerr << "weldcell: --section: no weld section '" << parser.value(sectionAtStart).toStdString() << "'\n";
      return 2;
    }
    workbench->setSection(parser.value(sectionAtStart).toStdString());
  }
  bool waitForProgram = false;
  if (parser.isSet(programAtStart) && window.cellModel()) {
    auto* workbench = window.weldDocks()->workbench();
    QObject::connect(workbench, &WeldWorkbench::programPlanned, &window,
                     [&window](const std::shared_ptr<const PlannedPath>& path) {
                       if (path && path->hasTrajectory()) {  // mid-weld of the first section
                         const auto& a = path->arcSpans;
                         window.flowDocks()->timeline()->setTime(a.empty() ? 0.4 * path->trajectory().duration()
                                                                           : 0.5 * (a.front().t0 + a.front().t1));
                       }
                     });
    waitForProgram = workbench->planProgram();
  }
  if (parser.isSet(benchmark)) {
    const int frames = parser.value(benchmark).toInt();
    const auto points = parser.value(benchmarkPoints).toULongLong();
    if (frames < 1 || points < 1 || !window.cellModel()) {
      std::cerr << "weldcell: --benchmark-fps needs N >= 1, M >= 1 and a project to open\n";
      return 2;
    }
    auto cloud = sensorCloudOfSize(*window.cellModel(), static_cast<std::size_t>(points));
    if (!cloud) {
      std::cerr << "weldcell: " << cloud.error().message << '\n';
      return 1;
    }
    window.flowDocks()->clouds()->addCloud("benchmark", *cloud);
    window.flowDocks()->clouds()->setColourByHeight(true);
    QTimer::singleShot(500, &window, [&window, frames] {
      // a user's orbit (a left drag: big clouds thinned while it lasts), then every point
      const auto r = measureOrbitFps(*window.viewport(), frames, 2.0, OrbitInput::MouseDrag);
      const auto full = measureOrbitFps(*window.viewport(), frames, 2.0, OrbitInput::CameraTurn);
      const QSize size = window.viewport()->size() * window.viewport()->devicePixelRatioF();
      std::cout << "benchmark-fps: " << r.frames << " frames in " << r.seconds << " s = " << r.fps
                << " frames/s (" << r.meanPaintMs << " ms/frame in paintGL) dragging; " << full.fps << " frames/s ("
                << full.meanPaintMs << " ms/frame) at full detail; " << window.flowDocks()->clouds()->totalPoints()
                << " cloud points, view " << size.width() << 'x' << size.height() << '\n';
      QApplication::exit(0);
    });
  }
  if (parser.isSet(screenshot)) {
    const QString out = parser.value(screenshot);
    const bool whole = parser.isSet(screenshotWindow);
    const auto shoot = [&window, out, whole] {
      QTimer::singleShot(1500, &window, [&window, out, whole] {
        if (!whole) QApplication::exit(window.saveScreenshot(out) ? 0 : 1);
        else QApplication::exit(window.grabWindow().save(out, "PNG") ? 0 : 1);
      });
    };
    if (waitForProgram)
      QObject::connect(window.weldDocks()->workbench(), &WeldWorkbench::programPlanned, &window, shoot);
    else
      shoot();
  }
  return QApplication::exec();
}
