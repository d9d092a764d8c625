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
    <name>PlanStatusText</name>
    <message>
        <location filename="../widgets/planning/PlanStatusText.cpp" line="+9"/>
        <source>success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>invalid input</source>
        <translation>ungültige Eingabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start out of limits</source>
        <translation>Start außerhalb der Achsgrenzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start in collision</source>
        <translation>Start in Kollision</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal out of limits</source>
        <translation>Ziel außerhalb der Achsgrenzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>goal in collision</source>
        <translation>Ziel in Kollision</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no solution</source>
        <translation>keine Lösung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>check failed</source>
        <translation>Prüfung nicht bestanden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>malformed trajectory</source>
        <translation>fehlerhafte Trajektorie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>wrong start</source>
        <translation>falscher Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>joint limit</source>
        <translation>Achsgrenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity limit</source>
        <translation>Geschwindigkeitsgrenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>acceleration limit</source>
        <translation>Beschleunigungsgrenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>collision</source>
        <translation>Kollision</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+2"/>
        <source>not checked: %1</source>
        <translation>nicht geprüft: %1</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>not checked</source>
        <translation>nicht geprüft</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>passed (%1 states checked)</source>
        <translation>bestanden (%1 Zustände geprüft)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>failed</source>
        <translation>nicht bestanden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>failed: %1 at t = %2 s (%3)</source>
        <translation>nicht bestanden: %1 bei t = %2 s (%3)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>all %1 transitions planned and checked</source>
        <translation>alle %1 Übergänge geplant und geprüft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>transition planned and checked</source>
        <translation>Übergang geplant und geprüft</translation>
    </message>
</context>
<context>
    <name>ProcedureFields</name>
    <message>
        <location filename="../widgets/properties/ProcedureFields.cpp" line="+51"/>
        <source>Edit weld procedure</source>
        <translation>Schweißanweisung bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit weld procedure of %1</source>
        <translation>Schweißanweisung von %1 bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weld procedure (every section)</source>
        <translation>Schweißanweisung (alle Abschnitte)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Weld procedure</source>
        <translation>Schweißanweisung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;Override&lt;/b&gt; of this section</source>
        <translation>&lt;b&gt;Eigene&lt;/b&gt; dieses Abschnitts</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The workpiece&apos;s (an edit overrides it here)</source>
        <translation>Vom Werkstück (eine Änderung gilt nur hier)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Use the Workpiece&apos;s</source>
        <translation>Die des Werkstücks verwenden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove this section&apos;s override</source>
        <translation>Die eigene Schweißanweisung dieses Abschnitts entfernen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Use the workpiece&apos;s procedure for %1</source>
        <translation>Schweißanweisung des Werkstücks für %1 verwenden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Source</source>
        <translation>Herkunft</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>travel speed</source>
        <translation>Schweißgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+7"/>
        <source>mm/s</source>
        <translation>mm/s</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>torch stand-off</source>
        <translation>Kontaktrohrabstand</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <location line="+1"/>
        <location line="+2"/>
        <location line="+17"/>
        <location line="+20"/>
        <location line="+1"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>work angle rule</source>
        <translation>Anstellwinkel-Regel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>bisector of the local dihedral angle Ψ</source>
        <translation>Winkelhalbierende des lokalen Flankenwinkels Ψ</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+44"/>
        <source>work angle offset</source>
        <translation>Anstellwinkel-Versatz</translation>
    </message>
    <message>
        <location line="-44"/>
        <location line="+1"/>
        <location line="+43"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>torch travel angle</source>
        <translation>Brenner-Neigungswinkel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>approach distance</source>
        <translation>Anfahrweg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>retract distance</source>
        <translation>Abfahrweg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>approach speed</source>
        <translation>Anfahrgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>path spacing</source>
        <translation>Punktabstand der Bahn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weave</source>
        <translation>Pendeln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>weave shape</source>
        <translation>Pendelform</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>zigzag</source>
        <translation>Zickzack</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>triangle</source>
        <translation>Dreieck</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>weave width</source>
        <translation>Pendelbreite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>weave frequency</source>
        <translation>Pendelfrequenz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>weave dwell</source>
        <translation>Verweilzeit am Rand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Pass %1</source>
        <translation>Lage %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pass %1 %2</source>
        <translation>Lage %1 %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>lateral offset</source>
        <translation>Seitenversatz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>normal offset</source>
        <translation>Höhenversatz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Add Pass</source>
        <translation>Lage hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A pass over the last one: 2 mm further out of the groove</source>
        <translation>Eine Lage über der letzten: 2 mm weiter aus der Fuge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove Last Pass</source>
        <translation>Letzte Lage entfernen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Add weld pass</source>
        <translation>Schweißlage hinzufügen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Remove weld pass</source>
        <translation>Schweißlage entfernen</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/shell/AboutDialog.cpp" line="+13"/>
        <source>&lt;h3&gt;WeldCell %1&lt;/h3&gt;&lt;p&gt;Offline programming for robotic welding of tubular T, Y and K joints: real-to-virtual mapping of the workpiece, torch goals, collision-free transitions, preview and export to the controller.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;PCL&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OMPL&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;FCL&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCASCADE&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;tinyxml2&lt;/td&gt;&lt;td&gt;%10&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Licensed under the BSD 3-Clause licence.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WeldCell %1&lt;/h3&gt;&lt;p&gt;Offline-Programmierung für das Roboterschweißen von T-, Y- und K-Rohrknoten: Abgleich des realen Werkstücks mit dem Modell, Brennerziele, kollisionsfreie Übergänge, Vorschau und Export an die Steuerung.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;VTK&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;PCL&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OMPL&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;FCL&lt;/td&gt;&lt;td&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCASCADE&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen&lt;/td&gt;&lt;td&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;tinyxml2&lt;/td&gt;&lt;td&gt;%10&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Lizenziert unter der BSD-3-Clause-Lizenz.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>About WeldCell</source>
        <translation>Über WeldCell</translation>
    </message>
    <message>
        <location filename="../widgets/tasks/BlockingTask.cpp" line="+14"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/goals/GoalHandle.cpp" line="+194"/>
        <source>Turn goal %1</source>
        <translation>Ziel %1 drehen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Move goal %1</source>
        <translation>Ziel %1 verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/registration/RegistrationPanel.cpp" line="+51"/>
        <source>x %1, y %2, z %3 mm; roll %4°, pitch %5°, yaw %6°</source>
        <translation>x %1, y %2, z %3 mm; Rollen %4°, Nicken %5°, Gieren %6°</translation>
    </message>
    <message>
        <location filename="../widgets/shell/FileImport.cpp" line="+24"/>
        <source>Projects, meshes and clouds (*.wcell *.step *.stp *.stl *.obj *.dae *.ply *.pcd);;All files (*)</source>
        <translation>Projekte, Bauteile und Punktwolken (*.wcell *.step *.stp *.stl *.obj *.dae *.ply *.pcd);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Workpiece with its seams (find the tubes and their intersections)</source>
        <translation>Werkstück mit seinen Nähten (Rohre und ihre Verschneidungen finden)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fixture</source>
        <translation>Vorrichtung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Workpiece without seams</source>
        <translation>Werkstück ohne Nähte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Point cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Import %1</source>
        <translation>%1 importieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import the file as (replacing the current workpiece):</source>
        <translation>Datei importieren als (ersetzt das aktuelle Werkstück):</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open a project before importing %1</source>
        <translation>Vor dem Import von %1 ein Projekt öffnen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Finding the seams of %1</source>
        <translation>Nähte von %1 werden gesucht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No seams found: %1 (import it as a workpiece without seams to use it as it is)</source>
        <translation>Keine Nähte gefunden: %1 (als Werkstück ohne Nähte importieren, um es so zu verwenden)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Import workpiece %1 with its seams</source>
        <translation>Werkstück %1 mit seinen Nähten importieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import workpiece %1</source>
        <translation>Werkstück %1 importieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import fixture %1</source>
        <translation>Vorrichtung %1 importieren</translation>
    </message>
    <message>
        <location filename="../widgets/shell/ProjectOpener.cpp" line="+10"/>
        <source>Opening %1 was cancelled</source>
        <translation>Öffnen von %1 abgebrochen</translation>
    </message>
</context>
<context>
    <name>WeldStatusText</name>
    <message>
        <location filename="../widgets/weld/WeldStatusText.cpp" line="+14"/>
        <source>welded whole</source>
        <translation>ganz geschweißt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>follows the operator&apos;s rotation curve</source>
        <translation>folgt der Drehkurve des Bedieners</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::AutosaveController</name>
    <message>
        <location filename="../widgets/shell/AutosaveController.cpp" line="+48"/>
        <source>Recover unsaved changes?</source>
        <translation>Nicht gespeicherte Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes from an earlier session (autosaved in %2, newer than the project). Recover them?</source>
        <translation>%1 hat nicht gespeicherte Änderungen aus einer früheren Sitzung (automatisch gespeichert in %2, neuer als das Projekt). Wiederherstellen?</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cannot recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::BoxPlotWidget</name>
    <message>
        <location filename="../widgets/plots/BoxPlotWidget.cpp" line="+47"/>
        <source>No successful trials yet</source>
        <translation>Noch keine erfolgreichen Versuche</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 (none)</source>
        <translation>%1 (keine)</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::CellDocument</name>
    <message>
        <location filename="../widgets/document/CellDocument.cpp" line="+34"/>
        <source>The cell has no file yet: use Save As.</source>
        <translation>Die Zelle hat noch keine Datei: „Speichern unter“ verwenden.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No cell is open.</source>
        <translation>Keine Zelle geöffnet.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1: no cell is open</source>
        <translation>%1: keine Zelle geöffnet</translation>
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
        <location line="+62"/>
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
    <name>weldcell::widgets::CropBoxEditor</name>
    <message>
        <location filename="../widgets/registration/CropBoxEditor.cpp" line="+19"/>
        <source>Crop box</source>
        <translation>Zuschnittquader</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Show crop box</source>
        <translation>Zuschnittquader zeigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>In the 3D view, drag a sphere to move that face of the box, the cube to move the whole box</source>
        <translation>In der 3D-Ansicht verschiebt eine gezogene Kugel diese Seite des Quaders, der gezogene Würfel den ganzen Quader</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The default crop: 350 mm around the virtual workpiece, above the bench</source>
        <translation>Standardzuschnitt: 350 mm um das virtuelle Werkstück, oberhalb des Werktischs</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (work frame)</source>
        <translation>%1 (Werkstücksystem)</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/export/ExportDialog.cpp" line="+39"/>
        <source>Export although the dense check did not pass (recorded in the file)</source>
        <translation>Trotz nicht bestandener dichter Prüfung exportieren (wird in der Datei vermerkt)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export Trajectory</source>
        <translation>Trajektorie exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export Weld Program</source>
        <translation>Schweißprogramm exportieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ABB RAPID with ArcWelding instructions (.mod)</source>
        <translation>ABB RAPID mit ArcWelding-Befehlen (.mod)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV: every sample, segment, section, TCP (.csv)</source>
        <translation>CSV: jeder Abtastpunkt, Segment, Abschnitt, TCP (.csv)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON weld program (.json)</source>
        <translation>JSON-Schweißprogramm (.json)</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+3"/>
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
        <location line="+9"/>
        <source>RAPID speeddata of the transitions (MoveAbsJ), e.g. v500; the welds run at the procedure&apos;s speed</source>
        <translation>RAPID-speeddata der Übergänge (MoveAbsJ), z. B. v500; geschweißt wird mit der Geschwindigkeit der Schweißanweisung</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>there is no planned trajectory to export</source>
        <translation>es gibt keine geplante Trajektorie zum Exportieren</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>there is no planned weld program to export</source>
        <translation>es gibt kein geplantes Schweißprogramm zum Exportieren</translation>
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
        <location line="+0"/>
        <source>Export weld program</source>
        <translation>Schweißprogramm exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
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
    <name>weldcell::widgets::FieldForm</name>
    <message>
        <location filename="../widgets/properties/FieldForm.cpp" line="+99"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::FlowDocks</name>
    <message>
        <location filename="../widgets/flow/FlowDocks.cpp" line="+64"/>
        <source>Plan</source>
        <comment>dock tab</comment>
        <translation>Planen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Compare</source>
        <comment>dock tab</comment>
        <translation>Vergleich</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clouds</source>
        <comment>dock tab</comment>
        <translation>Wolken</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+1"/>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+1"/>
        <source>Point Clouds</source>
        <translation>Punktwolken</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Weld program planned: %1</source>
        <translation>Schweißprogramm geplant: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weld program: %1</source>
        <translation>Schweißprogramm: %1</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+2"/>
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
        <source>Plan the transitions home → goal 1 → … across every weld section (no welds)</source>
        <translation>Die Übergänge Home → Ziel 1 → … über alle Schweißabschnitte planen (ohne Schweißungen)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Write what the timeline plays (the weld program, a sequence or a transition) as RAPID, CSV or JSON</source>
        <translation>Was die Zeitleiste abspielt (das Schweißprogramm, eine Sequenz oder einen Übergang) als RAPID, CSV oder JSON schreiben</translation>
    </message>
    <message>
        <location line="-12"/>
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
        <translation>Abspielen / &amp;Pause</translation>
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
        <location line="+7"/>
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
    <name>weldcell::widgets::GoalsPanel</name>
    <message>
        <location filename="../widgets/goals/GoalsPanel.cpp" line="+55"/>
        <source>From Seams</source>
        <translation>Aus Nähten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add at TCP</source>
        <translation>Am TCP anlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Prefer</source>
        <translation>Bevorzugen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Torch goals in their welding order; double-click to rename</source>
        <translation>Brennerziele in Schweißreihenfolge; Doppelklick zum Umbenennen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add a goal at each weld section start of the seams that has none</source>
        <translation>Ein Ziel am Anfang jedes Schweißabschnitts der Nähte anlegen, der noch keines hat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a goal at the robot&apos;s current TCP pose</source>
        <translation>Ein Ziel an der aktuellen TCP-Pose des Roboters anlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the goal earlier in the sequence</source>
        <translation>Das Ziel in der Reihenfolge nach vorn verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the goal later in the sequence</source>
        <translation>Das Ziel in der Reihenfolge nach hinten verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete the selected goal</source>
        <translation>Das gewählte Ziel löschen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>IK solution</source>
        <translation>IK-Lösung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Every IK solution of the selected goal: within limits first, nearest the preferred one</source>
        <translation>Alle IK-Lösungen des gewählten Ziels: zuerst die innerhalb der Grenzen, nach Nähe zur bevorzugten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Make the shown solution the goal&apos;s preferred one (saved with the cell)</source>
        <translation>Die angezeigte Lösung zur bevorzugten des Ziels machen (wird mit der Zelle gespeichert)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Jog</source>
        <translation>Handverfahren</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Rename goal %1</source>
        <translation>Ziel %1 umbenennen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Collisions are not checked: %1</source>
        <translation>Kollisionen werden nicht geprüft: %1</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Reachable, collision-free</source>
        <translation>Erreichbar, kollisionsfrei</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Select a goal to see its IK solutions.</source>
        <translation>Wählen Sie ein Ziel, um seine IK-Lösungen zu sehen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>collides</source>
        <translation>kollidiert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>outside limits</source>
        <translation>außerhalb der Grenzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 (%3°)</source>
        <translation>%1: %2 (%3°)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&lt;span style=&apos;color:#c01010&apos;&gt;%1 is unreachable: %2&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#c01010&apos;&gt;%1 ist nicht erreichbar: %2&lt;/span&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+13"/>
        <source>%1 is unreachable: %2</source>
        <translation>%1 ist nicht erreichbar: %2</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>%1: this solution is outside the joint limits</source>
        <translation>%1: diese Lösung liegt außerhalb der Gelenkgrenzen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: in collision: %2</source>
        <translation>%1: Kollision: %2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: reachable, collision-free (%2 of %3 solutions usable)</source>
        <translation>%1: erreichbar, kollisionsfrei (%2 von %3 Lösungen nutzbar)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The workpiece has no weld sections (a parametric joint, or a part imported with its seams, has them)</source>
        <translation>Das Werkstück hat keine Nahtabschnitte (ein parametrischer Knoten oder ein mit seinen Nähten importiertes Bauteil hat sie)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Every weld section has its goal already</source>
        <translation>Jeder Schweißabschnitt hat bereits sein Ziel</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Add %n goal(s) from the seams</source>
        <translation>
            <numerusform>%n Ziel aus den Nähten anlegen</numerusform>
            <numerusform>%n Ziele aus den Nähten anlegen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Add goal %1</source>
        <translation>Ziel %1 anlegen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reorder goal %1</source>
        <translation>Ziel %1 umsortieren</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Delete goal %1</source>
        <translation>Ziel %1 löschen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Prefer IK solution %1 for %2</source>
        <translation>IK-Lösung %1 für %2 bevorzugen</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::JogPanel</name>
    <message>
        <location filename="../widgets/goals/JogPanel.cpp" line="+65"/>
        <source>Jog %1 between its limits %2° and %3°</source>
        <translation>%1 zwischen den Grenzen %2° und %3° verfahren</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>TCP %1, %2, %3 mm</source>
        <translation>TCP %1, %2, %3 mm</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::LogDock</name>
    <message>
        <location filename="../widgets/shell/LogDock.cpp" line="+13"/>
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
        <location filename="../widgets/shell/MainWindow.cpp" line="+134"/>
        <source>Register</source>
        <comment>dock tab</comment>
        <translation>Abgleich</translation>
    </message>
    <message>
        <location line="-59"/>
        <source>%1 ms/frame</source>
        <translation>%1 ms/Bild</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Goals</source>
        <translation>Ziele</translation>
    </message>
    <message>
        <location line="+31"/>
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
        <location line="+2"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the project (atomically; the previous file is kept as .bak)</source>
        <translation>Das Projekt speichern (atomar; die vorherige Datei bleibt als .bak erhalten)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Import…</source>
        <translation>&amp;Importieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Import a mesh as the workpiece or a fixture, or a point cloud</source>
        <translation>Ein Netz als Werkstück oder Vorrichtung oder eine Punktwolke importieren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save &amp;Screenshot…</source>
        <translation>Bildschirm&amp;foto speichern…</translation>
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
        <translation>Ras&amp;ter</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Axes</source>
        <translation>&amp;Achsen</translation>
    </message>
    <message>
        <location line="+10"/>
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
        <location line="+8"/>
        <source>Opening %1</source>
        <translation>%1 wird geöffnet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Recover autosaved changes</source>
        <translation>Automatisch gespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+15"/>
        <source>Cannot save project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Save project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>WeldCell projects (*.wcell)</source>
        <translation>WeldCell-Projekte (*.wcell)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Unsaved changes</source>
        <translation>Nicht gespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The cell has unsaved changes. Save them?</source>
        <translation>Die Zelle hat nicht gespeicherte Änderungen. Jetzt speichern?</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+17"/>
        <source>Cannot import</source>
        <translation>Import nicht möglich</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Point cloud %1</source>
        <translation>Punktwolke %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Imported %1</source>
        <translation>%1 importiert</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Cannot save screenshot</source>
        <translation>Bildschirmfoto kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: the image could not be written</source>
        <translation>%1: das Bild konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1[*] — WeldCell</source>
        <translation>%1[*] — WeldCell</translation>
    </message>
    <message>
        <location line="-124"/>
        <location line="+16"/>
        <location line="+62"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="-294"/>
        <source>Edit refused</source>
        <translation>Änderung abgelehnt</translation>
    </message>
    <message>
        <location line="+249"/>
        <source>%1: not a project, part (STEP, STL, OBJ, PLY, DAE) or cloud (PCD, PLY)</source>
        <translation>%1: kein Projekt, Bauteil (STEP, STL, OBJ, PLY, DAE) und keine Punktwolke (PCD, PLY)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot load cloud</source>
        <translation>Punktwolke kann nicht geladen werden</translation>
    </message>
    <message>
        <location line="-167"/>
        <source>Undo History</source>
        <translation>Änderungsverlauf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <location line="+246"/>
        <source>No project</source>
        <translation>Kein Projekt</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::PlanningPanel</name>
    <message>
        <location filename="../widgets/planning/PlanningPanel.cpp" line="+41"/>
        <source>OMPL planner: BiTRRT (the paper&apos;s choice), PRM*, LBTRRT, RRT-Connect or RRT*</source>
        <translation>OMPL-Planer: BiTRRT (Wahl der Veröffentlichung), PRM*, LBTRRT, RRT-Connect oder RRT*</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Weighted c_pos + c_orient (the cell&apos;s weights)</source>
        <translation>Gewichtet c_pos + c_orient (Gewichte der Zelle)</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <source>Plan home → goal 1 → goal 2 → … across every weld section (Ctrl+Alt+P)</source>
        <translation>Home → Ziel 1 → Ziel 2 → … über alle Schweißabschnitte planen (Strg+Alt+P)</translation>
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
        <location filename="../widgets/plots/PlotWidget.cpp" line="+93"/>
        <source>No data</source>
        <translation>Keine Daten</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::ProgramPanel</name>
    <message>
        <location filename="../widgets/weld/ProgramPanel.cpp" line="+41"/>
        <source>Plan &amp;Program</source>
        <translation>&amp;Programm planen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move Up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move Down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Section</source>
        <translation>Abschnitt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Weld [mm]</source>
        <translation>Naht [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Weld [s]</source>
        <translation>Naht [s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Transition [s]</source>
        <translation>Übergang [s]</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Drag to reorder, untick to leave a section out, double-click to show it</source>
        <translation>Ziehen zum Umordnen, Haken entfernen zum Auslassen, Doppelklick zum Anzeigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan the whole weld program: welds, transitions, timing and the dense check (Ctrl+Shift+P)</source>
        <translation>Das ganze Schweißprogramm planen: Nähte, Übergänge, Zeitplanung und dichte Prüfung (Strg+Umschalt+P)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Colour by feasibility</source>
        <translation>Nach Machbarkeit färben</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Colour by AWS zone</source>
        <translation>Nach AWS-Zone färben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feasibility: welded green, unreachable spans red. Zones: toe orange, side blue, transition purple, heel teal</source>
        <translation>Machbarkeit: geschweißt grün, unerreichbare Stücke rot. Zonen: Toe orange, Seite blau, Übergang violett, Heel türkis</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>planning…</source>
        <translation>plane…</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>own procedure</source>
        <translation>eigene Schweißanweisung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>operator&apos;s rotation</source>
        <translation>Drehung des Bedieners</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>pass %1</source>
        <translation>Lage %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>left out</source>
        <translation>ausgelassen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>computing…</source>
        <translation>wird berechnet…</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The cell changed since the program was planned: plan it again.</source>
        <translation>Die Zelle wurde seit der Planung geändert: bitte neu planen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan Program welds every ticked section in this order.</source>
        <translation>„Programm planen“ schweißt jeden angehakten Abschnitt in dieser Reihenfolge.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not planned: %1</source>
        <translation>Nicht geplant: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>dense check passed</source>
        <translation>dichte Prüfung bestanden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 sections, %2 mm welded in %3 s, program %4 s: %5</source>
        <translation>%1 Abschnitte, %2 mm geschweißt in %3 s, Programm %4 s: %5</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+30"/>
        <source>Reorder weld program</source>
        <translation>Schweißprogramm umordnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Leave sections out of the program</source>
        <translation>Abschnitte aus dem Programm auslassen</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::PropertiesPanel</name>
    <message>
        <location filename="../widgets/properties/PropertiesPanel.cpp" line="+74"/>
        <source>Select an object in the scene tree or the 3D view.</source>
        <translation>Wählen Sie ein Objekt im Szenenbaum oder in der 3D-Ansicht.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a project to edit its cell.</source>
        <translation>Öffnen Sie ein Projekt, um seine Zelle zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&lt;b&gt;Robot&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Roboter&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Base pose</source>
        <translation>Pose der Basis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move robot base</source>
        <translation>Roboterbasis verschieben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pedestal</source>
        <translation>Sockel</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+15"/>
        <source>length x</source>
        <translation>Länge x</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+15"/>
        <source>width y</source>
        <translation>Breite y</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+15"/>
        <source>height z</source>
        <translation>Höhe z</translation>
    </message>
    <message>
        <location line="-13"/>
        <location line="+15"/>
        <location line="+47"/>
        <location line="+14"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+2"/>
        <location line="+12"/>
        <location line="+19"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="-107"/>
        <source>Resize pedestal</source>
        <translation>Sockelgröße ändern</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;Workbench&lt;/b&gt;</source>
        <translation>&lt;b&gt;Werktisch&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pose of the box centre</source>
        <translation>Pose der Quadermitte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move workbench</source>
        <translation>Werktisch verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Resize workbench</source>
        <translation>Werktischgröße ändern</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&lt;b&gt;Goal&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Ziel&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From</source>
        <translation>Herkunft</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>brace %1, section %2</source>
        <translation>Strebe %1, Abschnitt %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TCP pose</source>
        <translation>TCP-Pose</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move goal</source>
        <translation>Ziel verschieben</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;b&gt;Weld section&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Schweißabschnitt&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brace</source>
        <translation>Strebe</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;b&gt;Workpiece&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Werkstück&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+51"/>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Move workpiece</source>
        <translation>Werkstück verschieben</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+51"/>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Tubular %1 joint: chord</source>
        <translation>%1-Rohrknoten: Gurtrohr</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit joint parameters</source>
        <translation>Knotenparameter ändern</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>outer diameter D</source>
        <translation>Außendurchmesser D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>wall T</source>
        <translation>Wanddicke T</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>length L</source>
        <translation>Länge L</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gap g</source>
        <translation>Spalt g</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Brace %1</source>
        <translation>Strebe %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>outer diameter d</source>
        <translation>Außendurchmesser d</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>wall t</source>
        <translation>Wanddicke t</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>angle θ</source>
        <translation>Winkel θ</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+14"/>
        <location line="+1"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>position x</source>
        <translation>Position x</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weld sections</source>
        <translation>Schweißabschnitte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit weld sections</source>
        <translation>Schweißabschnitte ändern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sections per brace</source>
        <translation>Abschnitte je Strebe</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>stand-off</source>
        <translation>Brennerabstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>work angle</source>
        <translation>Anstellwinkel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>travel angle</source>
        <translation>Stechwinkel</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;b&gt;Fixture&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Vorrichtung&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move fixture</source>
        <translation>Vorrichtung verschieben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Box size</source>
        <translation>Quadergröße</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>size x</source>
        <translation>Größe x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>size y</source>
        <translation>Größe y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>size z</source>
        <translation>Größe z</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Resize fixture</source>
        <translation>Vorrichtungsgröße ändern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;Sensor&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Sensor&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pose (optical frame: z forward, y down)</source>
        <translation>Pose (optisches System: z nach vorn, y nach unten)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move sensor</source>
        <translation>Sensor verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Intrinsics</source>
        <translation>Intrinsische Parameter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit sensor intrinsics</source>
        <translation>Intrinsische Sensorparameter ändern</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+4"/>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fx</source>
        <translation>fx</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fy</source>
        <translation>fy</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cx</source>
        <translation>cx</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cy</source>
        <translation>cy</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>min range</source>
        <translation>min. Messabstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max range</source>
        <translation>max. Messabstand</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::RegistrationPanel</name>
    <message>
        <location filename="../widgets/registration/RegistrationPanel.cpp" line="+60"/>
        <location filename="../widgets/registration/RegistrationPanelForms.cpp" line="+69"/>
        <source>No scene clouds yet.</source>
        <translation>Noch keine Szenen-Punktwolken.</translation>
    </message>
    <message>
        <location filename="../widgets/registration/RegistrationPanelForms.cpp" line="-31"/>
        <source>Scene clouds</source>
        <translation>Szenen-Punktwolken</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Real workpiece offset along world x</source>
        <translation>Versatz des realen Werkstücks entlang Welt-x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>along world y</source>
        <translation>entlang Welt-y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>along world z</source>
        <translation>entlang Welt-z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real workpiece turn about world z</source>
        <translation>Drehung des realen Werkstücks um Welt-z</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+44"/>
        <location line="+1"/>
        <location line="+11"/>
        <location line="+11"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Real offset x y z, yaw</source>
        <translation>Realer Versatz x y z, Gieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor noise (Kinect model)</source>
        <translation>Sensorrauschen (Kinect-Modell)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Capture</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture the simulated real cell (workpiece at the offset) with the cell&apos;s virtual sensors</source>
        <translation>Die simulierte reale Zelle (Werkstück mit Versatz) mit den virtuellen Sensoren der Zelle aufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture Live</source>
        <translation>Live aufnehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Grab one frame per sensor from the connected OpenNI2 devices (the cell&apos;s k-th sensor from device #k), placed in the world by each sensor&apos;s pose</source>
        <translation>Je Sensor ein Bild von den angeschlossenen OpenNI2-Geräten aufnehmen (der k-te Sensor der Zelle vom Gerät #k), mit der Pose jedes Sensors in die Welt gesetzt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This build has no OpenNI2 support (PCL&apos;s OpenNI2 grabber)</source>
        <translation>Dieser Build hat keine OpenNI2-Unterstützung (OpenNI2-Grabber von PCL)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load Clouds…</source>
        <translation>Punktwolken laden…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load scene clouds (PCD or PLY, world frame)</source>
        <translation>Szenen-Punktwolken laden (PCD oder PLY, Weltkoordinaten)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Load scene clouds</source>
        <translation>Szenen-Punktwolken laden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Point clouds (*.pcd *.ply)</source>
        <translation>Punktwolken (*.pcd *.ply)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Filter and method</source>
        <translation>Filter und Verfahren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Difference of Normals</source>
        <translation>Normalendifferenz (DoN)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Keep the points where the normals at two scales differ: edges and the weld region</source>
        <translation>Die Punkte behalten, an denen die Normalen zweier Skalen abweichen: Kanten und der Nahtbereich</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>r1, r2, threshold</source>
        <translation>r1, r2, Schwelle</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Scene voxel</source>
        <translation>Szenen-Voxel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Global guess + ICP (point-to-plane)</source>
        <translation>Globale Schätzung + ICP (Punkt-zu-Ebene)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ICP point-to-point (paper)</source>
        <translation>ICP Punkt-zu-Punkt (Veröffentlichung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ICP point-to-plane</source>
        <translation>ICP Punkt-zu-Ebene</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ICP alone starts at the virtual pose; the global stage searches yaw and position first</source>
        <translation>ICP allein startet an der virtuellen Pose; die globale Stufe sucht zuerst Gierwinkel und Position</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>max distance</source>
        <translation>max. Abstand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>Register</source>
        <translation>Registrieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Find the workpiece in the scene clouds (off the GUI thread)</source>
        <translation>Das Werkstück in den Szenen-Punktwolken finden (außerhalb des GUI-Threads)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Before</source>
        <translation>Vorher</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After</source>
        <translation>Nachher</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The model cloud (orange) at the virtual workpiece pose, over the scene (blue)</source>
        <translation>Die Modellwolke (orange) in der virtuellen Werkstückpose, über der Szene (blau)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The model cloud (orange) at the registered pose, over the scene (blue)</source>
        <translation>Die Modellwolke (orange) in der registrierten Pose, über der Szene (blau)</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the virtual workpiece (and its seam goals) to the registered pose: one undo step</source>
        <translation>Das virtuelle Werkstück (samt seinen Nahtzielen) in die registrierte Pose verschieben: ein Rückgängig-Schritt</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>View:</source>
        <translation>Ansicht:</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Robustness sweep</source>
        <translation>Robustheitstest</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> mm / °</source>
        <translation> mm / °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest offset: millimetres for x, y, z; degrees for yaw</source>
        <translation>Größter Versatz: Millimeter für x, y, z; Grad für Gieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Run Sweep</source>
        <translation>Test starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Offset the real workpiece step by step, capture, register, and plot the errors (paper Fig. 4)</source>
        <translation>Das reale Werkstück schrittweise versetzen, aufnehmen, registrieren und die Fehler auftragen (Abb. 4 der Veröffentlichung)</translation>
    </message>
    <message>
        <location filename="../widgets/registration/RegistrationPanel.cpp" line="+63"/>
        <source>Capturing</source>
        <translation>Aufnahme läuft</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Grabbing</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Capture failed: %1</source>
        <translation>Aufnahme fehlgeschlagen: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%n cloud(s) captured, %1 points</source>
        <translation>
            <numerusform>%n Punktwolke aufgenommen, %1 Punkte</numerusform>
            <numerusform>%n Punktwolken aufgenommen, %1 Punkte</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; true pose %2</source>
        <translation>%1; wahre Pose %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (live)</source>
        <translation>%1 (live)</translation>
    </message>
    <message numerus="yes">
        <location line="+26"/>
        <source>%n cloud(s) loaded, %1 points</source>
        <translation>
            <numerusform>%n Punktwolke geladen, %1 Punkte</numerusform>
            <numerusform>%n Punktwolken geladen, %1 Punkte</numerusform>
        </translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Registering</source>
        <translation>Registrierung läuft</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Registration cancelled; the cell is unchanged.</source>
        <translation>Registrierung abgebrochen; die Zelle ist unverändert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registration failed: %1</source>
        <translation>Registrierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not converged: %1</source>
        <translation>Nicht konvergiert: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registered: RMSE %1 mm</source>
        <translation>Registriert: RMSE %1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registration did not converge</source>
        <translation>Registrierung nicht konvergiert</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Apply registration</source>
        <translation>Registrierung übernehmen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The virtual workpiece moved to the registered pose</source>
        <translation>Das virtuelle Werkstück wurde in die registrierte Pose verschoben</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Registration (%1) vs offset in %2</source>
        <translation>Registrierung (%1) über Versatz in %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sweep</source>
        <translation>Test läuft</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Sweep cancelled.</source>
        <translation>Test abgebrochen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweep failed: %1</source>
        <translation>Test fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The sweep plot could not be drawn: %1</source>
        <translation>Das Testdiagramm konnte nicht gezeichnet werden: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>Sweep done: %n offset(s)</source>
        <translation>
            <numerusform>Test fertig: %n Versatz</numerusform>
            <numerusform>Test fertig: %n Versätze</numerusform>
        </translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Capture or load the scene clouds, then register.</source>
        <translation>Szenen-Punktwolken aufnehmen oder laden, dann registrieren.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ready to register.</source>
        <translation>Bereit zum Registrieren.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;%1&lt;/b&gt; after %2 iterations, %3 s&lt;br&gt;fitness %4 mm², RMSE %5 mm, inliers %6 %, coverage %7 %, tilt %8°&lt;br&gt;T_world_part: %9</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; nach %2 Iterationen, %3 s&lt;br&gt;Fitness %4 mm², RMSE %5 mm, Inlier %6 %, Abdeckung %7 %, Neigung %8°&lt;br&gt;T_world_part: %9</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;br&gt;verdict: %1</source>
        <translation>&lt;br&gt;Urteil: %1</translation>
    </message>
    <message>
        <location filename="../widgets/registration/RegistrationPanelForms.cpp" line="-54"/>
        <source>Apply anyway (the pose did not pass the verdict)</source>
        <translation>Trotzdem übernehmen (die Pose hat das Urteil nicht bestanden)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Allow Apply of a pose that was not converged: the verdict&apos;s failed tests are shown above</source>
        <translation>Übernehmen einer nicht konvergierten Pose erlauben: die nicht bestandenen Prüfungen des Urteils stehen oben</translation>
    </message>
    <message>
        <location filename="../widgets/registration/RegistrationPanel.cpp" line="-129"/>
        <source>Apply registration (not converged, overridden)</source>
        <translation>Registrierung übernehmen (nicht konvergiert, erzwungen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The virtual workpiece moved to a pose that did not pass the verdict (overridden)</source>
        <translation>Das virtuelle Werkstück wurde auf eine Pose verschoben, die das Urteil nicht bestanden hat (erzwungen)</translation>
    </message>
    <message>
        <location line="+118"/>
        <source>Converged</source>
        <translation>Konvergiert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Not converged</source>
        <translation>Nicht konvergiert</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&lt;br&gt;error to the true pose: %1 mm, %2°</source>
        <translation>&lt;br&gt;Fehler zur wahren Pose: %1 mm, %2°</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::RotationMapPanel</name>
    <message>
        <location filename="../widgets/weld/RotationMapPanel.cpp" line="+22"/>
        <source>&amp;Optimise</source>
        <translation>&amp;Optimieren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The section and pass whose map is shown</source>
        <translation>Abschnitt und Lage, deren Karte gezeigt wird</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drop the operator&apos;s curve: the optimiser chooses the rotation again</source>
        <translation>Die Kurve des Bedieners verwerfen: der Optimierer wählt die Drehung wieder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a point to turn the torch; double-click adds one, right-click removes one</source>
        <translation>Punkt ziehen dreht den Brenner; Doppelklick fügt einen hinzu, Rechtsklick entfernt einen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a control point up or down to turn the torch about its axis, sideways to move it along the seam; double-click adds a point, right-click removes one.</source>
        <translation>Einen Stützpunkt nach oben oder unten ziehen dreht den Brenner um seine Achse, seitlich verschiebt ihn entlang der Naht; Doppelklick fügt einen hinzu, Rechtsklick entfernt einen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Section</source>
        <translation>Abschnitt</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1, pass %2</source>
        <translation>%1, Lage %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Open a project to program its welds.</source>
        <translation>Ein Projekt öffnen, um seine Nähte zu programmieren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Computing the map of %1…</source>
        <translation>Die Karte von %1 wird berechnet…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Double-click a section in the Program dock to see its optimisation map.</source>
        <translation>Einen Abschnitt im Programm-Dock doppelklicken, um seine Optimierungskarte zu sehen.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Rotation curve refused: %1</source>
        <translation>Drehkurve abgelehnt: %1</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::RotationMapWidget</name>
    <message>
        <location filename="../widgets/weld/RotationMapWidget.cpp" line="+39"/>
        <source>Drag a control point to change the torch rotation; double-click adds one, right-click removes it</source>
        <translation>Einen Stützpunkt ziehen, um die Brennerdrehung zu ändern; Doppelklick fügt einen hinzu, Rechtsklick entfernt ihn</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>Select a weld section to see its optimisation map.</source>
        <translation>Einen Schweißabschnitt wählen, um seine Optimierungskarte zu sehen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1, pass %2</source>
        <translation>%1, Lage %2</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>seam position [mm]</source>
        <translation>Position auf der Naht [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rotation [°]</source>
        <translation>Drehung [°]</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>reachable</source>
        <translation>erreichbar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>singular</source>
        <translation>singulär</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>colliding</source>
        <translation>kollidierend</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>out of limits</source>
        <translation>außerhalb der Grenzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unreachable</source>
        <translation>unerreichbar</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>operator&apos;s curve</source>
        <translation>Kurve des Bedieners</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>optimised</source>
        <translation>optimiert</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>s = %1 mm, rotation %2°: %3</source>
        <translation>s = %1 mm, Drehung %2°: %3</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::SceneTreeDock</name>
    <message>
        <location filename="../widgets/shell/SceneTreeDock.cpp" line="+32"/>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Objects of the cell; untick a group to hide it in the 3D view</source>
        <translation>Objekte der Zelle; Haken einer Gruppe entfernen, um sie in der 3D-Ansicht auszublenden</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1° … %2°</source>
        <translation>%1° … %2°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool</source>
        <translation>Werkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Workbench</source>
        <translation>Werktisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Workpiece</source>
        <translation>Werkstück</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fixtures</source>
        <translation>Vorrichtungen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×%2 px</source>
        <translation>%1×%2 px</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Goals</source>
        <translation>Ziele</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Seams</source>
        <translation>Schweißnähte</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sections</source>
        <translation>Abschnitte</translation>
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
        <location line="+42"/>
        <source>No trajectory: plan one in the Planning panel</source>
        <translation>Keine Trajektorie: im Bereich Planung eine planen</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>%1–%2 s: %3</source>
        <translation>%1–%2 s: %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 at %2 s</source>
        <translation>%1 bei %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1–%2 s: arc on, %3</source>
        <translation>%1–%2 s: Lichtbogen an, %3</translation>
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
        <location line="+42"/>
        <source>%1, pass %2 at %3 mm/s</source>
        <translation>%1, Lage %2 mit %3 mm/s</translation>
    </message>
    <message>
        <location line="+71"/>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::TrajectoryPlotsPanel</name>
    <message>
        <location filename="../widgets/plots/TrajectoryPlotsPanel.cpp" line="+22"/>
        <source>Joint positions</source>
        <translation>Gelenkstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <location line="+2"/>
        <location line="+2"/>
        <location line="+2"/>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="-8"/>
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
        <location line="+1"/>
        <location line="+10"/>
        <location line="+49"/>
        <source>TCP speed</source>
        <translation>TCP-Geschwindigkeit</translation>
    </message>
    <message>
        <location line="-58"/>
        <source>speed [mm/s]</source>
        <translation>Geschwindigkeit [mm/s]</translation>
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
        <location line="+2"/>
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
        <location line="+1"/>
        <source>The TCP&apos;s speed and, while welding, the travel speed of the weld procedure</source>
        <translation>Die Geschwindigkeit des TCP und beim Schweißen die Schweißgeschwindigkeit der Schweißanweisung</translation>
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
    <message>
        <location line="+27"/>
        <source>weld speed</source>
        <translation>Schweißgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>arc on</source>
        <translation>Lichtbogen an</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::WeldDocks</name>
    <message>
        <location filename="../widgets/flow/WeldDocks.cpp" line="+30"/>
        <source>Program</source>
        <translation>Programm</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>Optimisation Map</source>
        <translation>Optimierungskarte</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Program</source>
        <comment>dock tab</comment>
        <translation>Programm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Weld Program</source>
        <translation>Schweißprogramm</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Map</source>
        <comment>dock tab</comment>
        <translation>Karte</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Weld program not planned: %1</source>
        <translation>Schweißprogramm nicht geplant: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Plan &amp;Program</source>
        <translation>&amp;Programm planen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plan the whole weld program: every ticked section welded, the transitions between, timed and checked</source>
        <translation>Das ganze Schweißprogramm planen: jeder angehakte Abschnitt geschweißt, die Übergänge dazwischen, zeitlich geplant und geprüft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel Program &amp;Planning</source>
        <translation>Programm&amp;planung abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the weld program&apos;s planning</source>
        <translation>Die Planung des Schweißprogramms anhalten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Weld Paths</source>
        <translation>&amp;Schweißbahnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the weld paths on the seams</source>
        <translation>Die Schweißbahnen auf den Nähten zeigen</translation>
    </message>
</context>
<context>
    <name>weldcell::widgets::WeldWorkbench</name>
    <message>
        <location filename="../widgets/weld/WeldWorkbench.cpp" line="+82"/>
        <source>Weld paths: %1</source>
        <translation>Schweißbahnen: %1</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>no weld section is shown</source>
        <translation>es wird kein Schweißabschnitt gezeigt</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Rotation curve refused: %1</source>
        <translation>Drehkurve abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Edit rotation curve of %1</source>
        <translation>Drehkurve von %1 bearbeiten</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Optimise rotation of %1</source>
        <translation>Drehung von %1 optimieren</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Program planning cancelled</source>
        <translation>Programmplanung abgebrochen</translation>
    </message>
</context>
</TS>
