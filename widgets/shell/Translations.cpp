#include "widgets/shell/Translations.hpp"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace weldcell::widgets {

QString installTranslations(QApplication& app, const QString& language) {
  QString lang = language;
  if (lang.isEmpty()) lang = QSettings().value("ui/language").toString();
  if (lang.isEmpty()) lang = QLocale::system().name().section('_', 0, 0);
  if (lang == "en" || lang == "C") return "en";

  auto* ours = new QTranslator(&app);
  if (!ours->load(":/i18n/weldcell_" + lang + ".qm")) {
    delete ours;
    return "en";
  }
  QApplication::installTranslator(ours);
  auto* qt = new QTranslator(&app);
  if (qt->load("qtbase_" + lang, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(qt);
  else
    delete qt;
  return lang;
}

}  // namespace weldcell::widgets
