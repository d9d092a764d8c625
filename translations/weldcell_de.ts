<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ComparisonPanel</name>
    <message>
        <location filename="../widgets/planning/ComparisonPanel.cpp" line="+34"/>
        <source>Planning time</source>
        <translation>Planungszeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint path length</source>
        <translation>Gelenkpfadlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TCP path length</source>
        <translation>TCP-Pfadlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IC(c_pos)</source>
        <translation>IC(c_pos)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IC(c_orient)</source>
        <translation>IC(c_orient)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/shell/AboutDialog.cpp" line="+13"/>
        <source>&lt;h3&gt;WeldCell %1&lt;/h3&gt;&lt;p&gt;Offline programming for robotic welding of tubular T, Y and K joints: real-to-virtual mapping of the workpiece, torch goals, collision-free transitions, preview and export to the controller.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;PCL&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OMPL&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;FCL&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;assimp&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Licensed under the BSD 3-Clause licence.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WeldCell %1&lt;/h3&gt;&lt;p&gt;Offline-Programmierung für das Roboterschweißen von T-, Y- und K-Rohrknoten: Abgleich des realen Werkstücks mit dem Modell, Brennerziele, kollisionsfreie Übergänge, Vorschau und Export an die Steuerung.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;PCL&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OMPL&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;FCL&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;assimp&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Lizenziert unter der BSD-3-Clause-Lizenz.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>About WeldCell</source>
        <translation>Über WeldCell</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::BoxPlotWidget</name>
    <message>
        <location filename="../widgets/plots/BoxPlotWidget.cpp" line="+46"/>
        <source>No successful trials yet</source>
        <translation>Noch keine erfolgreichen Versuche</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1 (none)</source>
        <translation>%1 (keine)</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::CellDocument</name>
    <message>
        <location filename="../widgets/document/CellDocument.cpp" line="+34"/>
        <source>The cell has no file yet: use Save As.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No cell is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1: no cell is open</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::CloudPanel</name>
    <message>
        <location filename="../widgets/clouds/CloudPanel.cpp" line="+29"/>
        <source>&amp;Capture</source>
        <translation>&amp;Aufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Load…</source>
        <translation>&amp;Laden…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load a point cloud (PCD or PLY, world frame) (Ctrl+L)</source>
        <translation>Punktwolke laden (PCD oder PLY, Weltkoordinaten) (Strg+L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Capture a noisy cloud from each virtual RGB-D sensor of the cell</source>
        <translation>Mit jedem virtuellen RGB-D-Sensor der Zelle eine verrauschte Punktwolke aufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove the selected cloud from the view</source>
        <translation>Die gewählte Punktwolke aus der Ansicht entfernen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clouds in the view; untick to hide</source>
        <translation>Punktwolken in der Ansicht; Haken entfernen zum Ausblenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>By source</source>
        <translation>Nach Quelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>By height</source>
        <translation>Nach Höhe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One colour per cloud, or a blue-to-red map of the height (z)</source>
        <translation>Eine Farbe je Punktwolke oder eine Blau-Rot-Skala der Höhe (z)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Size of the points on screen</source>
        <translation>Größe der Punkte auf dem Bildschirm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Colour</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point size</source>
        <translation>Punktgröße</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Load point cloud</source>
        <translation>Punktwolke laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point clouds (*.pcd *.ply);;All files (*)</source>
        <translation>Punktwolken (*.pcd *.ply);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>%1 — %2 points</source>
        <translation>%1 — %2 Punkte</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>No clouds.</source>
        <translation>Keine Punktwolken.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 points in %2 clouds</source>
        <translation>%1 Punkte in %2 Punktwolken</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::ComparisonPanel</name>
    <message>
        <location filename="../widgets/planning/ComparisonPanel.cpp" line="+46"/>
        <source>&amp;Run Study</source>
        <translation>Studie &amp;starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Include %1 in the study</source>
        <translation>%1 in die Studie aufnehmen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Trials per planner and transition (the paper uses 15); trial k uses seed + k</source>
        <translation>Versuche je Planer und Übergang (die Veröffentlichung nutzt 15); Versuch k nutzt Startwert + k</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time limit of each trial</source>
        <translation>Zeitlimit je Versuch</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Seed of trial 0</source>
        <translation>Startwert von Versuch 0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_pos</source>
        <translation>c_pos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_orient</source>
        <translation>c_orient</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint path length</source>
        <translation>Gelenkpfadlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The objective every planner optimises</source>
        <translation>Das Ziel, das jeder Planer optimiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Planners</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trials</source>
        <translation>Versuche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time per trial</source>
        <translation>Zeit je Versuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Objective</source>
        <translation>Zielfunktion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan every transition home → goal 1 → … with each planner, trial by trial</source>
        <translation>Jeden Übergang Home → Ziel 1 → … mit jedem Planer planen, Versuch für Versuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the study; the trials done so far are kept</source>
        <translation>Studie abbrechen; die bisherigen Versuche bleiben erhalten</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Median [25th, 75th percentile] over the successful trials</source>
        <translation>Median [25., 75. Perzentil] über die erfolgreichen Versuche</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The metric the box plot shows</source>
        <translation>Die Kenngröße, die der Boxplot zeigt</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Tick at least one planner.</source>
        <translation>Mindestens einen Planer ankreuzen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Running…</source>
        <translation>Läuft…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Cannot run the study: %1</source>
        <translation>Studie nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cancelled: %1 trials done</source>
        <translation>Abgebrochen: %1 Versuche erledigt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 trials done</source>
        <translation>%1 Versuche erledigt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (%1 transitions); median [p25, p75] over successful trials</source>
        <translation> (%1 Übergänge); Median [p25, p75] über erfolgreiche Versuche</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/export/ExportDialog.cpp" line="+35"/>
        <source>Export although the dense check did not pass (recorded in the file)</source>
        <translation>Trotz nicht bestandener dichter Prüfung exportieren (wird in der Datei vermerkt)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export Trajectory</source>
        <translation>Trajektorie exportieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ABB RAPID module (.mod)</source>
        <translation>ABB-RAPID-Modul (.mod)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV: time, joints, TCP (.csv)</source>
        <translation>CSV: Zeit, Gelenke, TCP (.csv)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON trajectory (.json)</source>
        <translation>JSON-Trajektorie (.json)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The file format to write</source>
        <translation>Das zu schreibende Dateiformat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RAPID module name: letters, digits and &apos;_&apos;, at most 32</source>
        <translation>RAPID-Modulname: Buchstaben, Ziffern und &apos;_&apos;, höchstens 32</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RAPID speeddata of every MoveAbsJ, e.g. v500</source>
        <translation>RAPID-speeddata jedes MoveAbsJ, z. B. v500</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>RAPID zone between weld-section approach points [mm] (approach points are &apos;fine&apos;)</source>
        <translation>RAPID-Zone zwischen den Anfahrpunkten der Schweißabschnitte [mm] (Anfahrpunkte sind &apos;fine&apos;)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RAPID</source>
        <translation>RAPID</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Module</source>
        <translation>Modul</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zone</source>
        <translation>Zone</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Only for trajectories you have checked otherwise: the file says it was forced</source>
        <translation>Nur für anderweitig geprüfte Trajektorien: die Datei vermerkt den erzwungenen Export</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Save…</source>
        <translation>&amp;Speichern…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a file and write the trajectory</source>
        <translation>Datei wählen und die Trajektorie schreiben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>there is no planned trajectory to export</source>
        <translation>es gibt keine geplante Trajektorie zum Exportieren</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Dense check passed: %1</source>
        <translation>Dichte Prüfung bestanden: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Dense check did not pass: %1</source>
        <translation>Dichte Prüfung nicht bestanden: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Export trajectory</source>
        <translation>Trajektorie exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 files (*.%2)</source>
        <translation>%1-Dateien (*.%2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::FlowDocks</name>
    <message>
        <location filename="../widgets/flow/FlowDocks.cpp" line="+50"/>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planner Comparison</source>
        <translation>Planervergleich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point Clouds</source>
        <translation>Punktwolken</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Planned: %1</source>
        <translation>Geplant: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning: %1</source>
        <translation>Planung: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plan a trajectory first (Planning panel)</source>
        <translation>Zuerst eine Trajektorie planen (Bereich Planung)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Planning</source>
        <translation>&amp;Planung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan &amp;Transition</source>
        <translation>Ü&amp;bergang planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan the transition chosen in the Planning panel</source>
        <translation>Den im Bereich Planung gewählten Übergang planen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan &amp;Sequence</source>
        <translation>&amp;Folge planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan home → goal 1 → … across every weld section</source>
        <translation>Home → Ziel 1 → … über alle Schweißabschnitte planen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cancel Planning</source>
        <translation>Planung &amp;abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the planning that is running</source>
        <translation>Die laufende Planung abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Play / Pause</source>
        <translation>&amp;Abspielen / Pause</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Play the planned trajectory in the view</source>
        <translation>Die geplante Trajektorie in der Ansicht abspielen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Rewind</source>
        <translation>&amp;Zurückspulen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export Trajectory…</source>
        <translation>Trajektorie &amp;exportieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Write the planned trajectory as RAPID, CSV or JSON</source>
        <translation>Die geplante Trajektorie als RAPID, CSV oder JSON schreiben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare &amp;Planners…</source>
        <translation>Planer &amp;vergleichen…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The planner comparison study</source>
        <translation>Die Vergleichsstudie der Planer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Load Point Cloud…</source>
        <translation>Punktwolke &amp;laden…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Capture from &amp;Sensors</source>
        <translation>Von &amp;Sensoren aufnehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Capture a cloud from each virtual sensor of the cell</source>
        <translation>Mit jedem virtuellen Sensor der Zelle eine Punktwolke aufnehmen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>TCP &amp;Trail</source>
        <translation>TCP-&amp;Spur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the planned TCP path in the view</source>
        <translation>Den geplanten TCP-Pfad in der Ansicht zeigen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Dark Palette</source>
        <translation>&amp;Dunkle Farben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Dark colours for the whole application (kept between runs)</source>
        <translation>Dunkle Farben für die ganze Anwendung (bleibt gespeichert)</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::LogDock</name>
    <message>
        <location filename="../widgets/shell/LogDock.cpp" line="+12"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Messages from WeldCell&apos;s core appear here.</source>
        <translation>Meldungen des WeldCell-Kerns erscheinen hier.</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/shell/MainWindow.cpp" line="+61"/>
        <source>%1 ms/frame</source>
        <translation>%1 ms/Bild</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Select an object to edit it.</source>
        <translation>Wählen Sie ein Objekt zum Bearbeiten.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Real-to-virtual mapping.</source>
        <translation>Abgleich von realer und virtueller Zelle.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Goals</source>
        <translation>Ziele</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Torch goals and their IK solutions.</source>
        <translation>Brennerziele und ihre IK-Lösungen.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open Project…</source>
        <translation>Projekt &amp;öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open WeldCell project</source>
        <translation>WeldCell-Projekt öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>WeldCell projects (*.wcell);;All files (*)</source>
        <translation>WeldCell-Projekte (*.wcell);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open a .wcell project file</source>
        <translation>Eine .wcell-Projektdatei öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save &amp;Screenshot…</source>
        <translation>&amp;Bildschirmfoto speichern…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Front</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Right</source>
        <translation>&amp;Rechts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fit to &amp;View</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Grid</source>
        <translation>&amp;Raster</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Axes</source>
        <translation>&amp;Achsen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About WeldCell</source>
        <translation>Über &amp;WeldCell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot save screenshot</source>
        <translation>Bildschirmfoto kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: the image could not be written</source>
        <translation>%1: das Bild konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>No project</source>
        <translation>Kein Projekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — WeldCell</source>
        <translation>%1 — WeldCell</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::PlanningPanel</name>
    <message>
        <location filename="../widgets/planning/PlanningPanel.cpp" line="+40"/>
        <source>OMPL planner: BiTRRT (the paper&apos;s choice), PRM*, LBTRRT, RRT-Connect or RRT*</source>
        <translation>OMPL-Planer: BiTRRT (Wahl der Veröffentlichung), PRM*, LBTRRT, RRT-Connect oder RRT*</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>c_pos (TCP position)</source>
        <translation>c_pos (TCP-Position)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_orient (TCP orientation)</source>
        <translation>c_orient (TCP-Orientierung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint path length</source>
        <translation>Gelenkpfadlänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The integral cost the planner optimises (paper eq. 2-4)</source>
        <translation>Die Integralkosten, die der Planer optimiert (Gl. 2–4 der Veröffentlichung)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wall-time budget of the planner per transition</source>
        <translation>Zeitbudget des Planers je Übergang</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Random seed: the same seed reproduces the same path (leg k of a sequence uses seed + k)</source>
        <translation>Zufallsstartwert: derselbe Startwert ergibt denselben Pfad (Abschnitt k einer Folge nutzt Startwert + k)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Objective</source>
        <translation>Zielfunktion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time limit</source>
        <translation>Zeitlimit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Start of the transition: home or a goal</source>
        <translation>Beginn des Übergangs: Home oder ein Ziel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>End of the transition</source>
        <translation>Ende des Übergangs</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+34"/>
        <source>Transition</source>
        <translation>Übergang</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Plan &amp;Transition</source>
        <translation>Ü&amp;bergang planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan the transition From → To (Ctrl+T)</source>
        <translation>Den Übergang Von → Nach planen (Strg+T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan &amp;Sequence</source>
        <translation>&amp;Folge planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan home → goal 1 → goal 2 → … across every weld section (Ctrl+Shift+P)</source>
        <translation>Home → Ziel 1 → Ziel 2 → … über alle Schweißabschnitte planen (Strg+Umschalt+P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Return home</source>
        <translation>Zurück nach Home</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>End the sequence with a transition back to the home configuration</source>
        <translation>Die Folge mit einem Übergang zurück in die Home-Stellung beenden</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop planning (Esc)</source>
        <translation>Planung abbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Planning [ms]</source>
        <translation>Planung [ms]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>IC(c_pos)</source>
        <translation>IC(c_pos)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IC(c_orient)</source>
        <translation>IC(c_orient)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>One row per planned transition; IC values are the paper&apos;s integral costs</source>
        <translation>Eine Zeile je geplantem Übergang; IC-Werte sind die Integralkosten der Veröffentlichung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No trajectory planned yet.</source>
        <translation>Noch keine Trajektorie geplant.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Write the planned trajectory as ABB RAPID, CSV or JSON (Ctrl+E)</source>
        <translation>Die geplante Trajektorie als ABB RAPID, CSV oder JSON schreiben (Strg+E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare Planners…</source>
        <translation>Planer vergleichen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the planner comparison study on the cell&apos;s goals</source>
        <translation>Die Vergleichsstudie der Planer auf den Zielen der Zelle ausführen</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>Planning…</source>
        <translation>Planung läuft…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Dense check: %1 — trajectory %2 s</source>
        <translation>Dichte Prüfung: %1 — Trajektorie %2 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Dense check: %1</source>
        <translation>Dichte Prüfung: %1</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::PlotWidget</name>
    <message>
        <location filename="../widgets/plots/PlotWidget.cpp" line="+97"/>
        <source>No data</source>
        <translation>Keine Daten</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::SceneTreeDock</name>
    <message>
        <location filename="../widgets/shell/SceneTreeDock.cpp" line="+17"/>
        <source>Scene</source>
        <translation type="unfinished">Szene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Objects of the cell; untick a group to hide it in the 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1° … %2°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Workpiece</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fixtures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×%2 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Goals</source>
        <translation type="unfinished">Ziele</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Seams</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sections</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::TimelineBar</name>
    <message>
        <location filename="../widgets/timeline/TimelineBar.cpp" line="+17"/>
        <source>Click or drag to scrub the trajectory; red: the dense check fails there</source>
        <translation>Klicken oder ziehen, um durch die Trajektorie zu fahren; rot: dort schlägt die dichte Prüfung fehl</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>No trajectory: plan one in the Planning panel</source>
        <translation>Keine Trajektorie: im Bereich Planung eine planen</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1–%2 s: %3</source>
        <translation>%1–%2 s: %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 at %2 s</source>
        <translation>%1 bei %2 s</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::TimelinePanel</name>
    <message>
        <location filename="../widgets/timeline/TimelinePanel.cpp" line="+28"/>
        <source>Loop</source>
        <translation>Schleife</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Play / pause the trajectory (Space)</source>
        <translation>Trajektorie abspielen / anhalten (Leertaste)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Back to the start (Home)</source>
        <translation>Zurück zum Anfang (Pos1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Playback speed relative to real time</source>
        <translation>Wiedergabegeschwindigkeit relativ zur Echtzeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start again at the end</source>
        <translation>Am Ende von vorn beginnen</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::TrajectoryPlotsPanel</name>
    <message>
        <location filename="../widgets/plots/TrajectoryPlotsPanel.cpp" line="+19"/>
        <source>Joint positions</source>
        <translation>Gelenkstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <location line="+2"/>
        <location line="+2"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>angle [deg]</source>
        <translation>Winkel [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint velocities</source>
        <translation>Gelenkgeschwindigkeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity [deg/s]</source>
        <translation>Geschwindigkeit [°/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_pos: TCP distance to the transition&apos;s target</source>
        <translation>c_pos: TCP-Abstand zum Ziel des Übergangs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_pos [mm]</source>
        <translation>c_pos [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_orient: TCP orientation distance to the target</source>
        <translation>c_orient: Orientierungsabstand des TCP zum Ziel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_orient [-]</source>
        <translation>c_orient [-]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Positions</source>
        <translation>Stellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocities</source>
        <translation>Geschwindigkeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TCP costs</source>
        <translation>TCP-Kosten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint angles of the planned trajectory over time</source>
        <translation>Gelenkwinkel der geplanten Trajektorie über der Zeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint velocities over time (time-parameterised within the limits)</source>
        <translation>Gelenkgeschwindigkeiten über der Zeit (innerhalb der Grenzen zeitparametriert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_pos and c_orient along the path, per transition (paper eq. 3-4)</source>
        <translation>c_pos und c_orient entlang des Pfads, je Übergang (Gl. 3–4 der Veröffentlichung)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>joint %1</source>
        <translation>Gelenk %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>c_pos</source>
        <translation>c_pos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c_orient</source>
        <translation>c_orient</translation>
    </message>
</context>
</TS>
