<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>evmc::app::BuiltIn</name>
    <message>
        <source>Four-cube demo</source>
        <translation>Vier-Würfel-Demo</translation>
    </message>
    <message>
        <source>Four cubes in a row: cube 4 pivots onto cube 3, traverses over cubes 2 and 1, pivots down at the far end; then cube 3 pivots out of the plane about Y.</source>
        <translation>Vier Würfel in einer Reihe: Würfel 4 schwenkt auf Würfel 3, wandert über die Würfel 2 und 1, schwenkt am anderen Ende hinunter; dann schwenkt Würfel 3 um Y aus der Ebene.</translation>
    </message>
    <message>
        <source>Pivot primitive</source>
        <translation>Einzelschwenk</translation>
    </message>
    <message>
        <source>The paper&apos;s pivot: cube 2 swings 180 degrees about its shared edge with cube 1 and lands on top of it.</source>
        <translation>Der Schwenk aus dem Artikel: Würfel 2 schwingt 180 Grad um seine gemeinsame Kante mit Würfel 1 und landet auf ihm.</translation>
    </message>
    <message>
        <source>Traversal primitive</source>
        <translation>Einzelübergang</translation>
    </message>
    <message>
        <source>The paper&apos;s traversal: cube 3 turns 90 degrees from the face of cube 1 onto the face of cube 2.</source>
        <translation>Der Übergang aus dem Artikel: Würfel 3 dreht sich um 90 Grad von der Fläche von Würfel 1 auf die Fläche von Würfel 2.</translation>
    </message>
    <message>
        <source>chair to table</source>
        <translation>Stuhl zu Tisch</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 9 maneuvers, reached.</source>
        <translation>Geplant mit evmc plan: 9 Manöver, erreicht.</translation>
    </message>
    <message>
        <source>table to couch</source>
        <translation>Tisch zu Sofa</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 31 maneuvers, reached.</source>
        <translation>Geplant mit evmc plan: 31 Manöver, erreicht.</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>Stuhl</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube chair: 3x3 seat at y=1, back at y=2..3 along z=0, four legs at y=0 (y is up).</source>
        <translation>Der Stuhl aus 19 Würfeln aus dem Artikel: 3x3-Sitz bei y=1, Lehne bei y=2..3 entlang z=0, vier Beine bei y=0 (y zeigt nach oben).</translation>
    </message>
    <message>
        <source>Couch</source>
        <translation>Sofa</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube couch: 5x2 seat at y=1, back at y=2 along z=0, four legs at y=0 (y is up).</source>
        <translation>Das Sofa aus 19 Würfeln aus dem Artikel: 5x2-Sitz bei y=1, Lehne bei y=2 entlang z=0, vier Beine bei y=0 (y zeigt nach oben).</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tisch</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube table: 3x3 top at y=1, two rails at y=0 (z=0 and z=2), four legs at y=-1 (y is up).</source>
        <translation>Der Tisch aus 19 Würfeln aus dem Artikel: 3x3-Platte bei y=1, zwei Zargen bei y=0 (z=0 und z=2), vier Beine bei y=-1 (y zeigt nach oben).</translation>
    </message>
</context>
<context>
    <name>evmc::app::Document</name>
    <message>
        <source>cell %1 is already occupied</source>
        <translation>Zelle %1 ist bereits belegt</translation>
    </message>
    <message>
        <source>cell %1 touches no cube face</source>
        <translation>Zelle %1 berührt keine Würfelfläche</translation>
    </message>
    <message>
        <source>cell %1 cannot take a cube</source>
        <translation>Zelle %1 kann keinen Würfel aufnehmen</translation>
    </message>
    <message>
        <source>Add cube %1</source>
        <translation>Würfel %1 hinzufügen</translation>
    </message>
    <message>
        <source>nothing is selected</source>
        <translation>nichts ist ausgewählt</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>es gibt keinen Würfel %1</translation>
    </message>
    <message>
        <source>removing these cubes would split the structure</source>
        <translation>das Entfernen dieser Würfel würde die Struktur teilen</translation>
    </message>
    <message>
        <source>Remove cube %1</source>
        <translation>Würfel %1 entfernen</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cube(s)</source>
        <translation>
            <numerusform>%n Würfel entfernen</numerusform>
            <numerusform>%n Würfel entfernen</numerusform>
        </translation>
    </message>
    <message>
        <source>cell %1 is occupied</source>
        <translation>Zelle %1 ist belegt</translation>
    </message>
    <message>
        <source>the moved cubes would not be face-connected to the rest</source>
        <translation>die verschobenen Würfel hätten keine Flächenverbindung zum Rest</translation>
    </message>
    <message numerus="yes">
        <source>Move %n cube(s)</source>
        <translation>
            <numerusform>%n Würfel verschieben</numerusform>
            <numerusform>%n Würfel verschieben</numerusform>
        </translation>
    </message>
    <message>
        <source>pivot of cube %1</source>
        <translation>Schwenk von Würfel %1</translation>
    </message>
    <message>
        <source>traversal of cube %1</source>
        <translation>Übergang von Würfel %1</translation>
    </message>
    <message>
        <source>maneuver of cube %1</source>
        <translation>Manöver von Würfel %1</translation>
    </message>
    <message>
        <source>The saved configuration is not the one the script leads to at step %1; the script&apos;s is shown.</source>
        <translation>Die gespeicherte Konfiguration ist nicht die, zu der das Skript bei Schritt %1 führt; die des Skripts wird gezeigt.</translation>
    </message>
    <message>
        <source>Append %1</source>
        <translation>%1 anhängen</translation>
    </message>
    <message>
        <source>Insert %1 as step %2</source>
        <translation>%1 als Schritt %2 einfügen</translation>
    </message>
    <message>
        <source>there is no step %1</source>
        <translation>es gibt keinen Schritt %1</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>kein Schritt ausgewählt</translation>
    </message>
    <message>
        <source>Delete step %1</source>
        <translation>Schritt %1 löschen</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n steps</source>
        <translation>
            <numerusform>%n Schritt löschen</numerusform>
            <numerusform>%n Schritte löschen</numerusform>
        </translation>
    </message>
    <message>
        <source>Duplicate step %1</source>
        <translation>Schritt %1 duplizieren</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n steps</source>
        <translation>
            <numerusform>%n Schritt duplizieren</numerusform>
            <numerusform>%n Schritte duplizieren</numerusform>
        </translation>
    </message>
    <message>
        <source>steps move one place at a time</source>
        <translation>Schritte bewegen sich um eine Stelle</translation>
    </message>
    <message>
        <source>step %1 is already the first</source>
        <translation>Schritt %1 ist schon der erste</translation>
    </message>
    <message>
        <source>step %1 is already the last</source>
        <translation>Schritt %1 ist schon der letzte</translation>
    </message>
    <message>
        <source>Move step %1 up</source>
        <translation>Schritt %1 nach oben</translation>
    </message>
    <message>
        <source>Move step %1 down</source>
        <translation>Schritt %1 nach unten</translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps up</source>
        <translation>
            <numerusform>%n Schritt nach oben</numerusform>
            <numerusform>%n Schritte nach oben</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps down</source>
        <translation>
            <numerusform>%n Schritt nach unten</numerusform>
            <numerusform>%n Schritte nach unten</numerusform>
        </translation>
    </message>
    <message>
        <source>step %1 is already there</source>
        <translation>Schritt %1 ist schon dort</translation>
    </message>
    <message>
        <source>Move step %1 to %2</source>
        <translation>Schritt %1 nach %2 verschieben</translation>
    </message>
    <message>
        <source>the new order does not hold every step once</source>
        <translation>die neue Reihenfolge enthält nicht jeden Schritt genau einmal</translation>
    </message>
    <message>
        <source>nothing changed</source>
        <translation>nichts geändert</translation>
    </message>
    <message numerus="yes">
        <source>Reorder %n steps</source>
        <translation>
            <numerusform>%n Schritt umordnen</numerusform>
            <numerusform>%n Schritte umordnen</numerusform>
        </translation>
    </message>
    <message>
        <source>a wait lasts 0 to 3600 s</source>
        <translation>eine Wartezeit dauert 0 bis 3600 s</translation>
    </message>
    <message>
        <source>a phase lasts 0 to 60 s</source>
        <translation>eine Phase dauert 0 bis 60 s</translation>
    </message>
    <message>
        <source>the PWM duty is 0 to 255</source>
        <translation>das PWM-Tastverhältnis ist 0 bis 255</translation>
    </message>
    <message>
        <source>Edit step %1</source>
        <translation>Schritt %1 bearbeiten</translation>
    </message>
    <message>
        <source>a wait goes before a step: select one</source>
        <translation>eine Wartezeit steht vor einem Schritt: wählen Sie einen aus</translation>
    </message>
    <message>
        <source>a wait must last longer than 0 s</source>
        <translation>eine Wartezeit muss länger als 0 s sein</translation>
    </message>
    <message>
        <source>Wait %1 s before step %2</source>
        <translation>%1 s vor Schritt %2 warten</translation>
    </message>
    <message>
        <source>the start configuration is edited before step 1 only (the view shows the configuration before step %1): go to the start, or make this configuration the new start (Script menu)</source>
        <translation>die Startkonfiguration wird nur vor Schritt 1 bearbeitet (die Ansicht zeigt die Konfiguration vor Schritt %1): gehen Sie zum Start, oder machen Sie diese Konfiguration zum neuen Start (Menü Skript)</translation>
    </message>
    <message>
        <source>the last cube stays</source>
        <translation>der letzte Würfel bleibt</translation>
    </message>
    <message>
        <source>the configuration shown is already the start</source>
        <translation>die gezeigte Konfiguration ist schon der Start</translation>
    </message>
    <message>
        <source>Make the configuration before step %1 the start</source>
        <translation>Konfiguration vor Schritt %1 zum Start machen</translation>
    </message>
</context>
<context>
    <name>evmc::app::ForcesDock</name>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>gemessener Mittelwert +- 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>gemessen (roh)</translation>
    </message>
    <message>
        <source> A</source>
        <translation> A</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Degree of the polynomial mu(I) = c0 + c1 I + ...</source>
        <translation>Grad des Polynoms mu(I) = c0 + c1 I + ...</translation>
    </message>
    <message>
        <source>Load measured CSV...</source>
        <translation>Gemessene CSV laden...</translation>
    </message>
    <message>
        <source>Calibrate mu(I)</source>
        <translation>mu(I) kalibrieren</translation>
    </message>
    <message>
        <source>Least-squares fit of mu(I) to the loaded measurements</source>
        <translation>Kleinste-Quadrate-Anpassung von mu(I) an die geladenen Messwerte</translation>
    </message>
    <message>
        <source>Export plot...</source>
        <translation>Diagramm exportieren...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren...</translation>
    </message>
    <message>
        <source>gap between windings (mm)</source>
        <translation>Abstand zwischen den Wicklungen (mm)</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>Strom (A)</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>Kraft (mN)</translation>
    </message>
    <message>
        <source>Current (force vs gap)</source>
        <translation>Strom (Kraft über Abstand)</translation>
    </message>
    <message>
        <source>Gap (force vs current)</source>
        <translation>Abstand (Kraft über Strom)</translation>
    </message>
    <message>
        <source>mu(I) degree</source>
        <translation>Grad von mu(I)</translation>
    </message>
    <message>
        <source>%1: no measurements</source>
        <translation>%1: keine Messwerte</translation>
    </message>
    <message>
        <source>%1, line %2: gap %3 mm cannot be computed</source>
        <translation>%1, Zeile %2: Abstand %3 mm kann nicht berechnet werden</translation>
    </message>
    <message>
        <source>Load measurements first</source>
        <translation>Zuerst Messwerte laden</translation>
    </message>
    <message>
        <source>predicted, fitted mu(I)</source>
        <translation>vorhergesagt, angepasstes mu(I)</translation>
    </message>
    <message>
        <source>predicted, mu = %1</source>
        <translation>vorhergesagt, mu = %1</translation>
    </message>
    <message>
        <source>%1: the file must end in .png or .pdf</source>
        <translation>%1: die Datei muss auf .png oder .pdf enden</translation>
    </message>
    <message>
        <source>Load measured forces</source>
        <translation>Gemessene Kräfte laden</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s)</source>
        <translation>
            <numerusform>%1: %n Zeile</numerusform>
            <numerusform>%1: %n Zeilen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s). Fitted mu(%2 A) = %3; rms residual %4 mN; R^2 = %5</source>
        <translation>
            <numerusform>%1: %n Zeile. Angepasstes mu(%2 A) = %3; RMS-Residuum %4 mN; R^2 = %5</numerusform>
            <numerusform>%1: %n Zeilen. Angepasstes mu(%2 A) = %3; RMS-Residuum %4 mN; R^2 = %5</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::LinkDock</name>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>A listed serial port, or any path such as /dev/pts/5</source>
        <translation>Eine aufgeführte serielle Schnittstelle oder ein beliebiger Pfad wie /dev/pts/5</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Port:</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>Baud:</translation>
    </message>
    <message>
        <source>Raise DTR (resets a Nano on open)</source>
        <translation>DTR setzen (setzt einen Nano beim Öffnen zurück)</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>Status:</translation>
    </message>
    <message>
        <source>Health:</source>
        <translation>Qualität:</translation>
    </message>
    <message>
        <source>Schedule</source>
        <translation>Zeitplan</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Message slot:</source>
        <translation>Nachrichtenslot:</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>Ganzes Skript</translation>
    </message>
    <message>
        <source>Send:</source>
        <translation>Senden:</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Scharf schalten</translation>
    </message>
    <message>
        <source>Upload and arm; the transmitter&apos;s button starts it</source>
        <translation>Hochladen und scharf schalten; die Taste des Senders startet ihn</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Auslösen</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Every magnet off at once, ahead of the queue, then stop</source>
        <translation>Alle Magnete sofort aus, vor der Warteschlange, dann anhalten</translation>
    </message>
    <message>
        <source>Power down all</source>
        <translation>Alle abschalten</translation>
    </message>
    <message>
        <source>Progress:</source>
        <translation>Fortschritt:</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Save log...</source>
        <translation>Protokoll speichern...</translation>
    </message>
    <message>
        <source>Save the link log</source>
        <translation>Verbindungsprotokoll speichern</translation>
    </message>
    <message>
        <source>Logs (*.log *.txt)</source>
        <translation>Protokolle (*.log *.txt)</translation>
    </message>
    <message>
        <source>Type or pick a port first.</source>
        <translation>Geben Sie zuerst einen Port ein oder wählen Sie einen aus.</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <source>waiting for the transmitter...</source>
        <translation>warte auf den Sender...</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>Übertragung läuft</translation>
    </message>
    <message>
        <source>failed (connect again)</source>
        <translation>fehlgeschlagen (erneut verbinden)</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>Current step</source>
        <translation>Aktueller Schritt</translation>
    </message>
    <message>
        <source>Selected steps</source>
        <translation>Ausgewählte Schritte</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <source>The script has no steps: record some in the viewport.</source>
        <translation>Das Skript hat keine Schritte: zeichnen Sie welche in der Ansicht auf.</translation>
    </message>
    <message>
        <source>No step is selected.</source>
        <translation>Kein Schritt ausgewählt.</translation>
    </message>
    <message>
        <source>Every step has run: go back to send one.</source>
        <translation>Alle Schritte sind gelaufen: gehen Sie zurück, um einen zu senden.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: nothing can be sent from there.</source>
        <translation>Schritt %1 ist unzulässig: ab dort kann nichts gesendet werden.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: the run stops before it.</source>
        <translation>Schritt %1 ist unzulässig: der Lauf endet davor.</translation>
    </message>
    <message>
        <source>Step %1: cube %2 is beyond the 16-bit command word (IDs 1 to %3)</source>
        <translation>Schritt %1: Würfel %2 liegt außerhalb des 16-Bit-Befehlsworts (IDs 1 bis %3)</translation>
    </message>
    <message>
        <source>release</source>
        <translation>Freigabe</translation>
    </message>
    <message>
        <source>Step %1: cube %2 magnet %3 is switched on at PWM duty 0: the cube leaves it off</source>
        <translation>Schritt %1: Würfel %2, Magnet %3 wird mit PWM 0 eingeschaltet: der Würfel lässt ihn aus</translation>
    </message>
    <message>
        <source>Step %1: PWM duty %2 is outside the transmitter&apos;s 0 to 255; it is sent as %3</source>
        <translation>Schritt %1: PWM %2 liegt außerhalb der 0 bis 255 des Senders; gesendet wird %3</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>wartet</translation>
    </message>
    <message>
        <source>step %1 of %2, %3</source>
        <translation>Schritt %1 von %2, %3</translation>
    </message>
    <message>
        <source>steps %1 to %2 done</source>
        <translation>Schritte %1 bis %2 erledigt</translation>
    </message>
    <message>
        <source>stopped at %1</source>
        <translation>angehalten bei %1</translation>
    </message>
    <message>
        <source>Cannot save the log: %1</source>
        <translation>Das Protokoll kann nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Raise DTR</source>
        <translation>DTR setzen</translation>
    </message>
    <message numerus="yes">
        <source>Step %1, %2: slot %3 has %4 commands; one radio message carries %5, so %n spill(s) into the next slot (%6 ms late)</source>
        <translation>
            <numerusform>Schritt %1, %2: Slot %3 hat %4 Befehle; eine Funknachricht trägt %5, also rutscht %n in den nächsten Slot (%6 ms später)</numerusform>
            <numerusform>Schritt %1, %2: Slot %3 hat %4 Befehle; eine Funknachricht trägt %5, also rutschen %n in den nächsten Slot (%6 ms später)</numerusform>
        </translation>
    </message>
    <message>
        <source>round trip %1; acknowledged %2, refused %3, sent again %4, errors %5</source>
        <translation>Umlaufzeit %1; bestätigt %2, abgelehnt %3, erneut gesendet %4, Fehler %5</translation>
    </message>
    <message numerus="yes">
        <source>Steps %1 to %2: %Ln command(s) in %3 slots of %4 ms (%5 s)</source>
        <translation>
            <numerusform>Schritte %1 bis %2: %Ln Befehl in %3 Slots zu %4 ms (%5 s)</numerusform>
            <numerusform>Schritte %1 bis %2: %Ln Befehle in %3 Slots zu %4 ms (%5 s)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::MainWindow</name>
    <message>
        <source>EVMC projects (*.evmc);;Scripts and shapes (*.json *.csv);;All files (*)</source>
        <translation>EVMC-Projekte (*.evmc);;Skripte und Formen (*.json *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Maneuvers</source>
        <translation>Manöver</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>The new language applies from the next start.</source>
        <translation>Die neue Sprache gilt ab dem nächsten Start.</translation>
    </message>
    <message>
        <source>Ready. Open a project or pick a built-in script in the Maneuvers dock.</source>
        <translation>Bereit. Öffnen Sie ein Projekt oder wählen Sie ein eingebautes Skript im Manöver-Fenster.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Maneuver Mode (select, then click an arrow)</source>
        <translation>&amp;Manövermodus (auswählen, dann einen Pfeil klicken)</translation>
    </message>
    <message>
        <source>&amp;Add Cubes (click a face)</source>
        <translation>Würfel &amp;hinzufügen (eine Fläche klicken)</translation>
    </message>
    <message>
        <source>Remo&amp;ve Cubes (click a cube)</source>
        <translation>Würfel &amp;entfernen (einen Würfel klicken)</translation>
    </message>
    <message>
        <source>&amp;Delete Selection</source>
        <translation>Auswahl &amp;löschen</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Fit to View</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Fenster</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About EVMC</source>
        <translation>&amp;Über EVMC</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1[*] - EVMC</source>
        <translation>%1[*] - EVMC</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>Das Projekt hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>%1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Save As</source>
        <translation>Speichern unter</translation>
    </message>
    <message>
        <source>EVMC projects (*.evmc)</source>
        <translation>EVMC-Projekte (*.evmc)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>About EVMC</source>
        <translation>Über EVMC</translation>
    </message>
    <message>
        <source>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control: design lattices of ElectroVoxel cubes, script their pivots and traversals, see every electromagnet each phase switches, and stream the commands to the cubes.&lt;/p&gt;&lt;p&gt;After Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control: Gitter aus ElectroVoxel-Würfeln entwerfen, ihre Schwenks und Traversen skripten, jeden Elektromagneten sehen, den jede Phase schaltet, und die Befehle an die Würfel senden.&lt;/p&gt;&lt;p&gt;Nach Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>Forces</source>
        <translation>Kräfte</translation>
    </message>
    <message>
        <source>&amp;Plan to Target...</source>
        <translation>Auf Ziel &amp;planen...</translation>
    </message>
    <message numerus="yes">
        <source>Planned %n maneuver(s)</source>
        <translation>
            <numerusform>%n Manöver geplant</numerusform>
            <numerusform>%n Manöver geplant</numerusform>
        </translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>Restart EVMC now in the new language?</source>
        <translation>EVMC jetzt in der neuen Sprache neu starten?</translation>
    </message>
    <message>
        <source>The run is complete.</source>
        <translation>Der Lauf ist abgeschlossen.</translation>
    </message>
    <message>
        <source>The run stopped at step %1; every magnet is off.</source>
        <translation>Der Lauf hielt bei Schritt %1 an; alle Magnete sind aus.</translation>
    </message>
    <message>
        <source>Edit the start</source>
        <translation>Start bearbeiten</translation>
    </message>
    <message>
        <source>Cubes are added, removed and moved in the start configuration, before step 1; the view shows the configuration before step %1.

Make this configuration the new start? The steps before it leave the script (Undo brings them back).</source>
        <translation>Würfel werden in der Startkonfiguration, vor Schritt 1, hinzugefügt, entfernt und verschoben; die Ansicht zeigt die Konfiguration vor Schritt %1.

Diese Konfiguration zum neuen Start machen? Die Schritte davor verlassen das Skript (Rückgängig holt sie zurück).</translation>
    </message>
    <message numerus="yes">
        <source>Plan of %n maneuver(s)</source>
        <translation>
            <numerusform>Plan mit %n Manöver</numerusform>
            <numerusform>Plan mit %n Manövern</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Script</source>
        <translation>&amp;Skript</translation>
    </message>
    <message>
        <source>Make This Configuration the &amp;Start</source>
        <translation>Diese Konfiguration zum &amp;Start machen</translation>
    </message>
    <message>
        <source>The configuration shown is the new start.</source>
        <translation>Die gezeigte Konfiguration ist der neue Start.</translation>
    </message>
    <message>
        <source>&amp;Export Script...</source>
        <translation>Skript &amp;exportieren...</translation>
    </message>
    <message>
        <source>Export Script</source>
        <translation>Skript exportieren</translation>
    </message>
    <message>
        <source>Scripts (*.json)</source>
        <translation>Skripte (*.json)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>(step %1 is illegal: run-script stops there)</source>
        <translation>(Schritt %1 ist unzulässig: run-script hält dort an)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %Ln cube(s)</source>
        <translation>
            <numerusform>%1 geöffnet: %Ln Würfel</numerusform>
            <numerusform>%1 geöffnet: %Ln Würfel</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::ManeuverDock</name>
    <message>
        <source>Release</source>
        <translation>Freigabe</translation>
    </message>
    <message>
        <source>Built-in scripts and shapes</source>
        <translation>Eingebaute Skripte und Formen</translation>
    </message>
    <message>
        <source>Open script...</source>
        <translation>Skript öffnen...</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop after the current maneuver</source>
        <translation>Nach dem aktuellen Manöver anhalten</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>Sofort anhalten</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>sofort</translation>
    </message>
    <message>
        <source>Animation speed: 1 x is real time, 0 skips the animation</source>
        <translation>Animationsgeschwindigkeit: 1 x ist Echtzeit, 0 überspringt die Animation</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <source>Phase / cube</source>
        <translation>Phase / Würfel</translation>
    </message>
    <message>
        <source>Magnet</source>
        <translation>Magnet</translation>
    </message>
    <message>
        <source>Polarity</source>
        <translation>Polarität</translation>
    </message>
    <message>
        <source>Duty</source>
        <translation>Tastgrad</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>auf Würfel %1</translation>
    </message>
    <message>
        <source>Step %1: %2 of cube %3 on cube %4, %5 s</source>
        <translation>Schritt %1: %2 von Würfel %3 auf Würfel %4, %5 s</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>Würfel %1</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 s)</translation>
    </message>
    <message>
        <source>The script has run to its end.</source>
        <translation>Das Skript ist bis zum Ende gelaufen.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>script&apos;s</source>
        <translation>Skript</translation>
    </message>
    <message>
        <source>Run the current step</source>
        <translation>Aktuellen Schritt ausführen</translation>
    </message>
    <message>
        <source>Run the steps one after another</source>
        <translation>Schritte nacheinander ausführen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Back to the start configuration (step 1)</source>
        <translation>Zurück zur Startkonfiguration (Schritt 1)</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Aufzeichnen</translation>
    </message>
    <message>
        <source>On: a click on a green arrow adds the maneuver after the current step. Off: it only previews it</source>
        <translation>An: ein Klick auf einen grünen Pfeil fügt das Manöver nach dem aktuellen Schritt ein. Aus: nur Vorschau</translation>
    </message>
    <message>
        <source>&amp;Delete Steps</source>
        <translation>Schritte &amp;löschen</translation>
    </message>
    <message>
        <source>Delete the selected steps</source>
        <translation>Ausgewählte Schritte löschen</translation>
    </message>
    <message>
        <source>D&amp;uplicate Steps</source>
        <translation>Schritte d&amp;uplizieren</translation>
    </message>
    <message>
        <source>Copy the selected steps after the last of them</source>
        <translation>Ausgewählte Schritte hinter den letzten von ihnen kopieren</translation>
    </message>
    <message>
        <source>Move Steps &amp;Up</source>
        <translation>Schritte nach &amp;oben</translation>
    </message>
    <message>
        <source>Move the selected steps one place earlier</source>
        <translation>Ausgewählte Schritte eine Stelle nach vorn</translation>
    </message>
    <message>
        <source>Move Steps Do&amp;wn</source>
        <translation>Schritte nach &amp;unten</translation>
    </message>
    <message>
        <source>Move the selected steps one place later</source>
        <translation>Ausgewählte Schritte eine Stelle nach hinten</translation>
    </message>
    <message>
        <source>Insert &amp;Wait</source>
        <translation>&amp;Wartezeit einfügen</translation>
    </message>
    <message>
        <source>Wait 0.5 s more before the selected step</source>
        <translation>0,5 s länger vor dem ausgewählten Schritt warten</translation>
    </message>
    <message>
        <source>&amp;Go to Step</source>
        <translation>&amp;Gehe zu Schritt</translation>
    </message>
    <message>
        <source>Show the configuration before the selected step</source>
        <translation>Konfiguration vor dem ausgewählten Schritt zeigen</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>kein Schritt ausgewählt</translation>
    </message>
    <message>
        <source>Steps:</source>
        <translation>Schritte:</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Aufzeichnen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Hoch</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Runter</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>Warten</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Gehe zu</translation>
    </message>
    <message>
        <source>Selected step</source>
        <translation>Ausgewählter Schritt</translation>
    </message>
    <message>
        <source>Wait before:</source>
        <translation>Warten davor:</translation>
    </message>
    <message>
        <source>Launch:</source>
        <translation>Start:</translation>
    </message>
    <message>
        <source>Travel:</source>
        <translation>Flug:</translation>
    </message>
    <message>
        <source>Catch:</source>
        <translation>Fang:</translation>
    </message>
    <message>
        <source>PWM duty of every magnet of this maneuver, 0..255</source>
        <translation>PWM-Tastverhältnis aller Magnete dieses Manövers, 0..255</translation>
    </message>
    <message>
        <source>PWM duty:</source>
        <translation>PWM-Tastverhältnis:</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>%1. %2 about %3 %4</source>
        <translation>%1. %2 um %3 %4</translation>
    </message>
    <message>
        <source>(wait %1 s)</source>
        <translation>(%1 s warten)</translation>
    </message>
    <message>
        <source>[own timing]</source>
        <translation>[eigene Zeiten]</translation>
    </message>
    <message>
        <source>%1  -- step %2 illegal: %3</source>
        <translation>%1  -- Schritt %2 unzulässig: %3</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>Schritt %1</translation>
    </message>
    <message>
        <source>The script has no maneuvers: with Record on, click a green arrow.</source>
        <translation>Das Skript hat keine Manöver: klicken Sie bei eingeschaltetem Aufzeichnen auf einen grünen Pfeil.</translation>
    </message>
    <message>
        <source>Every step has run.</source>
        <translation>Alle Schritte sind gelaufen.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: %2</source>
        <translation>Schritt %1 ist unzulässig: %2</translation>
    </message>
    <message>
        <source>Stopped before step %1, which is illegal: %2</source>
        <translation>Vor Schritt %1 angehalten, der unzulässig ist: %2</translation>
    </message>
    <message>
        <source>Ste&amp;p</source>
        <translation>Sch&amp;ritt</translation>
    </message>
    <message>
        <source>P&amp;lay</source>
        <translation>Abspie&amp;len</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;topp</translation>
    </message>
    <message>
        <source>Back to the S&amp;tart</source>
        <translation>Zurück zum S&amp;tart</translation>
    </message>
</context>
<context>
    <name>evmc::app::PlanDialog</name>
    <message>
        <source>Plan to target</source>
        <translation>Auf Ziel planen</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>Eingebaut: %1</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>Datei...</translation>
    </message>
    <message>
        <source>Target shape:</source>
        <translation>Zielform:</translation>
    </message>
    <message>
        <source>Place the target anywhere (best translation)</source>
        <translation>Ziel beliebig platzieren (beste Verschiebung)</translation>
    </message>
    <message>
        <source>Cube types must match</source>
        <translation>Würfeltypen müssen übereinstimmen</translation>
    </message>
    <message>
        <source>no cap</source>
        <translation>keine Obergrenze</translation>
    </message>
    <message>
        <source> maneuvers</source>
        <translation> Manöver</translation>
    </message>
    <message>
        <source>Move cap:</source>
        <translation>Manöver-Obergrenze:</translation>
    </message>
    <message numerus="yes">
        <source>Start: %n cube(s).</source>
        <translation>
            <numerusform>Start: %n Würfel.</numerusform>
            <numerusform>Start: %n Würfel.</numerusform>
        </translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planen</translation>
    </message>
    <message>
        <source>Load as script</source>
        <translation>Als Skript laden</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>Zielform</translation>
    </message>
    <message>
        <source>Shapes and scripts (*.json *.csv);;All files (*)</source>
        <translation>Formen und Skripte (*.json *.csv);;Alle Dateien (*)</translation>
    </message>
    <message numerus="yes">
        <source>Target: %1, %n cube(s).</source>
        <translation>
            <numerusform>Ziel: %1, %n Würfel.</numerusform>
            <numerusform>Ziel: %1, %n Würfel.</numerusform>
        </translation>
    </message>
    <message>
        <source>Planning...</source>
        <translation>Planung läuft...</translation>
    </message>
    <message>
        <source>Plan to %1</source>
        <translation>Plan zu %1</translation>
    </message>
    <message>
        <source>Planned by EVMC: %1 maneuvers (%2 pivots, %3 traversals), %4 of %5 cubes on the target.</source>
        <translation>Geplant von EVMC: %1 Manöver (%2 Schwenks, %3 Traversen), %4 von %5 Würfeln am Ziel.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Processor time for the whole planning: building a complete plan, then shortening it</source>
        <translation>Prozessorzeit für die ganze Planung: einen vollständigen Plan bauen, dann kürzen</translation>
    </message>
    <message>
        <source>Time budget:</source>
        <translation>Zeitbudget:</translation>
    </message>
    <message numerus="yes">
        <source>The target has %n cube(s), the configuration %1: they must be equal.</source>
        <translation>
            <numerusform>Das Ziel hat %n Würfel, die Konfiguration %1: Die Zahlen müssen gleich sein.</numerusform>
            <numerusform>Das Ziel hat %n Würfel, die Konfiguration %1: Die Zahlen müssen gleich sein.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 2 of 2, shortening: the best complete plan has %n maneuver(s); %1 of %2 s of processor time used (Cancel keeps the best plan).</source>
        <translation>
            <numerusform>Stufe 2 von 2, Kürzen: Der beste vollständige Plan hat %n Manöver; %1 von %2 s Prozessorzeit verbraucht (Abbrechen behält den besten Plan).</numerusform>
            <numerusform>Stufe 2 von 2, Kürzen: Der beste vollständige Plan hat %n Manöver; %1 von %2 s Prozessorzeit verbraucht (Abbrechen behält den besten Plan).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n cube(s) on the target</source>
        <translation>
            <numerusform>%1 von %n Würfel auf dem Ziel</numerusform>
            <numerusform>%1 von %n Würfeln auf dem Ziel</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The move cap stopped the plan after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Die Manövergrenze hat den Plan nach %n Manöver beendet: %1.</numerusform>
            <numerusform>Die Manövergrenze hat den Plan nach %n Manövern beendet: %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>No legal way on after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Nach %n Manöver kein zulässiger Weg weiter: %1.</numerusform>
            <numerusform>Nach %n Manövern kein zulässiger Weg weiter: %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Nach %n Manöver abgebrochen: %1.</numerusform>
            <numerusform>Nach %n Manövern abgebrochen: %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 1 of 2, building a complete plan: %1 of %n cube(s) placed; maneuvers so far: %2.</source>
        <translation>
            <numerusform>Stufe 1 von 2, vollständigen Plan bauen: %1 von %n Würfel platziert; bisherige Manöver: %2.</numerusform>
            <numerusform>Stufe 1 von 2, vollständigen Plan bauen: %1 von %n Würfeln platziert; bisherige Manöver: %2.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reached the target in %n maneuver(s) (pivots: %1, traversals: %2); %3 s of processor time, %4 s in all.</source>
        <translation>
            <numerusform>Ziel in %n Manöver erreicht (Schwenks: %1, Übergänge: %2); %3 s Prozessorzeit, %4 s insgesamt.</numerusform>
            <numerusform>Ziel in %n Manövern erreicht (Schwenks: %1, Übergänge: %2); %3 s Prozessorzeit, %4 s insgesamt.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::PreviewDock</name>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Microgravity</source>
        <translation>Mikrogravitation</translation>
    </message>
    <message>
        <source>Air table</source>
        <translation>Lufttisch</translation>
    </message>
    <message>
        <source>Gravity on a table</source>
        <translation>Schwerkraft auf einem Tisch</translation>
    </message>
    <message>
        <source>Current maneuver</source>
        <translation>Aktuelles Manöver</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>Ganzes Skript</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Echtzeit</translation>
    </message>
    <message>
        <source>%1x slow motion</source>
        <translation>%1x Zeitlupe</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Simulate with ODE: magnet forces from the force model, switched by the phase schedule</source>
        <translation>Mit ODE simulieren: Magnetkräfte aus dem Kraftmodell, geschaltet nach dem Phasenplan</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>Noch nicht ausgeführt.</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>Scharnierwinkel (Grad)</translation>
    </message>
    <message>
        <source>force (N): &gt; 0 repels</source>
        <translation>Kraft (N): &gt; 0 abstoßend</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Umgebung</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Simulating...</source>
        <translation>Simuliere...</translation>
    </message>
    <message>
        <source>Step %1, cube %2: %3</source>
        <translation>Schritt %1, Würfel %2: %3</translation>
    </message>
    <message>
        <source>hinge angle</source>
        <translation>Scharnierwinkel</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1 deg</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Cube</source>
        <translation>Würfel</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Swing (s)</source>
        <translation>Schwung (s)</translation>
    </message>
    <message>
        <source>Caught (s)</source>
        <translation>Gefangen (s)</translation>
    </message>
    <message>
        <source>Caught: %1 of %2.</source>
        <translation>Gefangen: %1 von %2.</translation>
    </message>
    <message>
        <source>Force law</source>
        <translation>Kraftgesetz</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874</source>
        <translation>mu = 874 (Veröffentlichung)</translation>
    </message>
    <message>
        <source>Physical core</source>
        <translation>Physikalischer Kern</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874 holds at every current (the force grows with I^2); the physical core saturates, with nothing fitted (its force table takes a few seconds on the first run); a calibrated mu(I) comes from the Forces dock</source>
        <translation>mu = 874 der Veröffentlichung gilt bei jedem Strom (die Kraft wächst mit I^2); der physikalische Kern sättigt, nichts ist angepasst (seine Krafttabelle braucht beim ersten Lauf einige Sekunden); ein kalibriertes mu(I) kommt aus dem Kräfte-Panel</translation>
    </message>
    <message>
        <source>Calibrated mu(I)</source>
        <translation>Kalibriertes mu(I)</translation>
    </message>
    <message>
        <source>New measurements were loaded: calibrate again in the Forces dock to use mu(I); the paper&apos;s mu is chosen until then</source>
        <translation>Neue Messungen wurden geladen: kalibrieren Sie im Kräfte-Dock erneut, um mu(I) zu verwenden; bis dahin ist das mu des Artikels gewählt</translation>
    </message>
</context>
<context>
    <name>evmc::app::Renderer</name>
    <message>
        <source>cannot create an OpenGL 3.3 core context</source>
        <translation>kein OpenGL-3.3-Core-Kontext möglich</translation>
    </message>
    <message>
        <source>cannot make the OpenGL context current</source>
        <translation>der OpenGL-Kontext kann nicht aktiviert werden</translation>
    </message>
    <message>
        <source>the OpenGL shaders do not build: %1</source>
        <translation>die OpenGL-Shader lassen sich nicht bauen: %1</translation>
    </message>
</context>
<context>
    <name>evmc::app::SettingsDock</name>
    <message>
        <source>Show cube IDs</source>
        <translation>Würfel-IDs anzeigen</translation>
    </message>
    <message>
        <source>Show magnet IDs and polarities</source>
        <translation>Magnet-IDs und Polaritäten anzeigen</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>sofort</translation>
    </message>
    <message>
        <source>Animation speed:</source>
        <translation>Animationsgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Detailed (frame, connectors, magnets)</source>
        <translation>Detailliert (Rahmen, Verbinder, Magnete)</translation>
    </message>
    <message>
        <source>Proxy (plain cubes, fastest)</source>
        <translation>Vereinfacht (einfache Würfel, am schnellsten)</translation>
    </message>
    <message>
        <source>Render fidelity:</source>
        <translation>Darstellungsqualität:</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
    <message>
        <source>Show occupancy requirements</source>
        <translation>Belegungsbedingungen anzeigen</translation>
    </message>
    <message>
        <source>For the maneuver under the mouse or the script&apos;s next one: green cells must be empty, amber cells occupied</source>
        <translation>Für das Manöver unter der Maus oder das nächste des Skripts: grüne Zellen müssen leer, gelbe belegt sein</translation>
    </message>
    <message>
        <source>A new language applies from the next start (the window offers to restart).</source>
        <translation>Eine neue Sprache gilt ab dem nächsten Start (das Fenster bietet einen Neustart an).</translation>
    </message>
    <message>
        <source>Detailed</source>
        <translation>Detailliert</translation>
    </message>
    <message>
        <source>Proxy</source>
        <translation>Vereinfacht</translation>
    </message>
</context>
<context>
    <name>evmc::app::Viewport</name>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>Würfel %1 um %2 %3</translation>
    </message>
    <message>
        <source>counter-clockwise</source>
        <translation>gegen den Uhrzeigersinn</translation>
    </message>
    <message>
        <source>clockwise</source>
        <translation>im Uhrzeigersinn</translation>
    </message>
    <message>
        <source>%1: pivot (180 degrees) on cube %2</source>
        <translation>%1: Schwenk (180 Grad) auf Würfel %2</translation>
    </message>
    <message>
        <source>%1: traversal (90 degrees) along cube %2 to cube %3</source>
        <translation>%1: Traverse (90 Grad) an Würfel %2 entlang zu Würfel %3</translation>
    </message>
    <message>
        <source>%1: not possible: %2</source>
        <translation>%1: nicht möglich: %2</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>Pivot of cube %1 on cube %2</source>
        <translation>Schwenk von Würfel %1 auf Würfel %2</translation>
    </message>
    <message>
        <source>Traversal of cube %1 along cube %2</source>
        <translation>Traverse von Würfel %1 an Würfel %2 entlang</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is not available: %1</source>
        <translation>OpenGL 3.3 ist nicht verfügbar: %1</translation>
    </message>
    <message>
        <source>Cannot add a cube: %1</source>
        <translation>Würfel kann nicht hinzugefügt werden: %1</translation>
    </message>
    <message>
        <source>Cannot remove cube %1: %2</source>
        <translation>Würfel %1 kann nicht entfernt werden: %2</translation>
    </message>
    <message>
        <source>Cube %1 at %2</source>
        <translation>Würfel %1 bei %2</translation>
    </message>
    <message>
        <source>Cannot move the selection: %1</source>
        <translation>Auswahl kann nicht verschoben werden: %1</translation>
    </message>
    <message>
        <source>Cannot remove the selection: %1</source>
        <translation>Auswahl kann nicht entfernt werden: %1</translation>
    </message>
    <message>
        <source>%1 of cube %2, phase %3 of 3: %4</source>
        <translation>%1 von Würfel %2, Phase %3 von 3: %4</translation>
    </message>
    <message>
        <source>Pivot</source>
        <translation>Schwenk</translation>
    </message>
    <message>
        <source>Traversal</source>
        <translation>Traverse</translation>
    </message>
    <message>
        <source>must be empty</source>
        <translation>muss frei sein</translation>
    </message>
    <message>
        <source>must be occupied</source>
        <translation>muss belegt sein</translation>
    </message>
    <message>
        <source>A run is being streamed: the view follows it.</source>
        <translation>Ein Lauf wird gesendet: die Ansicht folgt ihm.</translation>
    </message>
    <message>
        <source>%1: recorded as step %2</source>
        <translation>%1: als Schritt %2 aufgezeichnet</translation>
    </message>
    <message>
        <source>%1: preview only, recording is off (the script is unchanged)</source>
        <translation>%1: nur Vorschau, Aufzeichnen ist aus (das Skript bleibt unverändert)</translation>
    </message>
    <message>
        <source>Run stopped at step %1: every magnet off</source>
        <translation>Lauf bei Schritt %1 angehalten: alle Magnete aus</translation>
    </message>
    <message>
        <source>target of the plan</source>
        <translation>Ziel des Plans</translation>
    </message>
</context>
<context>
    <name>evmc::app::cli::Text</name>
    <message>
        <source>Time the 3D renderer on N cubes and print milliseconds per frame</source>
        <translation>Den 3D-Renderer mit N Würfeln messen und Millisekunden pro Bild ausgeben</translation>
    </message>
    <message>
        <source>Validate a shape or script file and report every error</source>
        <translation>Eine Form- oder Skriptdatei prüfen und jeden Fehler melden</translation>
    </message>
    <message>
        <source>Decode a 16-bit command word</source>
        <translation>Ein 16-Bit-Befehlswort dekodieren</translation>
    </message>
    <message>
        <source>Encode a magnet command as a 16-bit word</source>
        <translation>Einen Magnetbefehl als 16-Bit-Wort kodieren</translation>
    </message>
    <message>
        <source>Write a script&apos;s timed command schedule as a C header or CSV</source>
        <translation>Den zeitgesteuerten Befehlsplan eines Skripts als C-Header oder CSV schreiben</translation>
    </message>
    <message>
        <source>Render a configuration to an image with the 3D renderer</source>
        <translation>Eine Konfiguration mit dem 3D-Renderer als Bild ausgeben</translation>
    </message>
    <message>
        <source>Replay a script and print every maneuver&apos;s magnet assignments</source>
        <translation>Ein Skript nachspielen und die Magnetbelegung jedes Manövers ausgeben</translation>
    </message>
    <message>
        <source>Stream a script to the transmitter over a serial port</source>
        <translation>Ein Skript über eine serielle Schnittstelle an den Sender übertragen</translation>
    </message>
    <message>
        <source>Usage: evmc [command] [options]</source>
        <translation>Aufruf: evmc [Befehl] [Optionen]</translation>
    </message>
    <message>
        <source>Without a command, evmc opens the main window.</source>
        <translation>Ohne Befehl öffnet evmc das Hauptfenster.</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Befehle:</translation>
    </message>
    <message>
        <source>Run &apos;evmc &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Führen Sie &apos;evmc &lt;Befehl&gt; --help&apos; aus, um die Optionen eines Befehls zu sehen.</translation>
    </message>
    <message>
        <source>Exit codes: 0 success, 1 illegal maneuver, 2 bad input, 3 run-time failure.</source>
        <translation>Exit-Codes: 0 Erfolg, 1 unzulässiges Manöver, 2 fehlerhafte Eingabe, 3 Laufzeitfehler.</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in %1</source>
        <translation>
            <numerusform>%n Fehler in %1</numerusform>
            <numerusform>%n Fehler in %1</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>unbekannter Befehl &apos;%1&apos;</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in the coil file %1</source>
        <translation>
            <numerusform>%n Fehler in der Spulendatei %1</numerusform>
            <numerusform>%n Fehler in der Spulendatei %1</numerusform>
        </translation>
    </message>
    <message>
        <source>evmc coil info: the electromagnet&apos;s wire length, resistance, copper mass, inductance, time constant and power. Without --coil, the paper&apos;s coil (800 turns of 34 AWG on a 3.25 x 55.5 mm Fair-Rite 77 rod).</source>
        <translation>evmc coil info: Drahtlänge, Widerstand, Kupfermasse, Induktivität, Zeitkonstante und Leistung des Elektromagneten. Ohne --coil die Spule aus dem Artikel (800 Windungen 34 AWG auf einem Fair-Rite-77-Stab von 3.25 x 55.5 mm).</translation>
    </message>
    <message>
        <source>The subcommand (info)</source>
        <translation>Der Unterbefehl (info)</translation>
    </message>
    <message>
        <source>Coil file (JSON, see docs/forces.md)</source>
        <translation>Spulendatei (JSON, siehe docs/forces.md)</translation>
    </message>
    <message>
        <source>Supply voltage for current and power (default: the drive current)</source>
        <translation>Versorgungsspannung für Strom und Leistung (Standard: der Betriebsstrom)</translation>
    </message>
    <message>
        <source>usage: evmc coil info [--coil FILE] [--voltage V] (see &apos;evmc coil --help&apos;)</source>
        <translation>Aufruf: evmc coil info [--coil FILE] [--voltage V] (siehe &apos;evmc coil --help&apos;)</translation>
    </message>
    <message>
        <source>--voltage &apos;%1&apos; is not a positive number of volts</source>
        <translation>--voltage &apos;%1&apos; ist keine positive Spannung in Volt</translation>
    </message>
    <message>
        <source>Coil: %1 turns in %2 layer(s) of %3 AWG on a %4 mm x %5 mm core</source>
        <translation>Spule: %1 Windungen in %2 Lage(n) aus %3 AWG auf einem Kern von %4 mm x %5 mm</translation>
    </message>
    <message>
        <source>wire: %1 mm copper, %2 mm insulated; pitch %3 mm; %4 turns per layer</source>
        <translation>Draht: %1 mm Kupfer, %2 mm isoliert; Steigung %3 mm; %4 Windungen pro Lage</translation>
    </message>
    <message>
        <source>winding: %1 mm long, filament radius %2 mm (first layer), outside radius %3 mm</source>
        <translation>Wicklung: %1 mm lang, Filamentradius %2 mm (erste Lage), Außenradius %3 mm</translation>
    </message>
    <message>
        <source>Wire length: %1 m</source>
        <translation>Drahtlänge: %1 m</translation>
    </message>
    <message>
        <source>Resistance (copper, 20 C): %1 ohm</source>
        <translation>Widerstand (Kupfer, 20 C): %1 Ohm</translation>
    </message>
    <message>
        <source>(measured: %1 ohm)</source>
        <translation>(gemessen: %1 Ohm)</translation>
    </message>
    <message>
        <source>Copper mass: %1 g</source>
        <translation>Kupfermasse: %1 g</translation>
    </message>
    <message>
        <source>Inductance (Wheeler): air core %1 mH, with the rod %2 mH (estimate)</source>
        <translation>Induktivität (Wheeler): Luftspule %1 mH, mit Stab %2 mH (Schätzung)</translation>
    </message>
    <message>
        <source>(measured: %1 mH)</source>
        <translation>(gemessen: %1 mH)</translation>
    </message>
    <message>
        <source>Time constant L/R: %1 ms (%2)</source>
        <translation>Zeitkonstante L/R: %1 ms (%2)</translation>
    </message>
    <message>
        <source>measured L and R</source>
        <translation>gemessene L und R</translation>
    </message>
    <message>
        <source>estimated values</source>
        <translation>geschätzte Werte</translation>
    </message>
    <message>
        <source>Core: demagnetizing factor %1, apparent permeability %2 (initial %3), saturation %4 T; effective mu for forces %5</source>
        <translation>Kern: Entmagnetisierungsfaktor %1, scheinbare Permeabilität %2 (Anfangswert %3), Sättigung %4 T; effektives mu für Kräfte %5</translation>
    </message>
    <message>
        <source>At %1 V: %2 A, %3 W (R = %4 ohm)</source>
        <translation>Bei %1 V: %2 A, %3 W (R = %4 Ohm)</translation>
    </message>
    <message>
        <source>At the drive current: %1 V for %2 A, %3 W (R = %4 ohm)</source>
        <translation>Beim Betriebsstrom: %1 V für %2 A, %3 W (R = %4 Ohm)</translation>
    </message>
    <message>
        <source>Steady state reached (99 %) after %1 ms</source>
        <translation>Stationärer Zustand (99 %) nach %1 ms erreicht</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>Usage: evmc encode CUBE MAGNET POLARITY</source>
        <translation>Aufruf: evmc encode CUBE MAGNET POLARITY</translation>
    </message>
    <message>
        <source>Prints the 16-bit signed command word for cube ID 1..511, magnet ID 1..12 and polarity -1, 0 or +1.</source>
        <translation>Gibt das vorzeichenbehaftete 16-Bit-Befehlswort für Würfel-ID 1..511, Magnet-ID 1..12 und Polarität -1, 0 oder +1 aus.</translation>
    </message>
    <message>
        <source>encode takes three arguments: CUBE MAGNET POLARITY (see &apos;evmc encode --help&apos;)</source>
        <translation>encode erwartet drei Argumente: CUBE MAGNET POLARITY (siehe &apos;evmc encode --help&apos;)</translation>
    </message>
    <message>
        <source>CUBE &apos;%1&apos; is not a cube ID in 1..%2</source>
        <translation>CUBE &apos;%1&apos; ist keine Würfel-ID in 1..%2</translation>
    </message>
    <message>
        <source>MAGNET &apos;%1&apos; is not a magnet ID in 1..12</source>
        <translation>MAGNET &apos;%1&apos; ist keine Magnet-ID in 1..12</translation>
    </message>
    <message>
        <source>POLARITY &apos;%1&apos; is not -1, 0 or +1</source>
        <translation>POLARITY &apos;%1&apos; ist nicht -1, 0 oder +1</translation>
    </message>
    <message>
        <source>Usage: evmc decode VALUE</source>
        <translation>Aufruf: evmc decode VALUE</translation>
    </message>
    <message>
        <source>Decodes a 16-bit command word, given as a signed decimal (-32768..32767) or as hex (0x0000..0xFFFF).</source>
        <translation>Dekodiert ein 16-Bit-Befehlswort, angegeben als vorzeichenbehaftete Dezimalzahl (-32768..32767) oder hexadezimal (0x0000..0xFFFF).</translation>
    </message>
    <message>
        <source>decode takes one argument: VALUE (see &apos;evmc decode --help&apos;)</source>
        <translation>decode erwartet ein Argument: VALUE (siehe &apos;evmc decode --help&apos;)</translation>
    </message>
    <message>
        <source>VALUE &apos;%1&apos; is not a 16-bit word (-32768..32767 or 0x0000..0xFFFF)</source>
        <translation>VALUE &apos;%1&apos; ist kein 16-Bit-Wort (-32768..32767 oder 0x0000..0xFFFF)</translation>
    </message>
    <message>
        <source>invalid word: cube ID 0 in a magnet command</source>
        <translation>ungültiges Wort: Würfel-ID 0 in einem Magnetbefehl</translation>
    </message>
    <message>
        <source>invalid word: magnet ID outside 1..12</source>
        <translation>ungültiges Wort: Magnet-ID außerhalb von 1..12</translation>
    </message>
    <message>
        <source>invalid word: polarity code 2 is not defined</source>
        <translation>ungültiges Wort: Polaritätscode 2 ist nicht definiert</translation>
    </message>
    <message>
        <source>invalid word: unknown control opcode</source>
        <translation>ungültiges Wort: unbekannter Steuer-Opcode</translation>
    </message>
    <message>
        <source>invalid word: reserved bits are set</source>
        <translation>ungültiges Wort: reservierte Bits sind gesetzt</translation>
    </message>
    <message>
        <source>every cube</source>
        <translation>alle Würfel</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>Würfel %1</translation>
    </message>
    <message>
        <source>control %1 for %2</source>
        <translation>Steuerbefehl %1 für %2</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3</source>
        <translation>Würfel %1 Magnet %2 Polarität %3</translation>
    </message>
    <message>
        <source>Writes the timed command schedule of a script: every magnet command in its message slot, as a C header (an array to flash into a microcontroller) or as CSV.</source>
        <translation>Schreibt den zeitgesteuerten Befehlsplan eines Skripts: jeden Magnetbefehl in seinem Nachrichtenslot, als C-Header (ein Array zum Flashen in einen Mikrocontroller) oder als CSV.</translation>
    </message>
    <message>
        <source>Script file (.json)</source>
        <translation>Skriptdatei (.json)</translation>
    </message>
    <message>
        <source>c-header or csv</source>
        <translation>c-header oder csv</translation>
    </message>
    <message>
        <source>Write to OUT instead of the standard output</source>
        <translation>In OUT statt in die Standardausgabe schreiben</translation>
    </message>
    <message>
        <source>Message slot in ms (default 20)</source>
        <translation>Nachrichtenslot in ms (Standard 20)</translation>
    </message>
    <message>
        <source>export-commands takes one FILE (see &apos;evmc export-commands --help&apos;)</source>
        <translation>export-commands erwartet ein Argument FILE (siehe &apos;evmc export-commands --help&apos;)</translation>
    </message>
    <message>
        <source>--format c-header|csv is required</source>
        <translation>--format c-header|csv ist erforderlich</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not c-header or csv</source>
        <translation>--format &apos;%1&apos; ist weder c-header noch csv</translation>
    </message>
    <message>
        <source>--slot-ms &apos;%1&apos; is not a number from %2 to 255</source>
        <translation>--slot-ms &apos;%1&apos; ist keine Zahl von %2 bis 255</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Coil file (JSON; default: the paper&apos;s coil)</source>
        <translation>Spulendatei (JSON; Standard: die Spule aus dem Artikel)</translation>
    </message>
    <message>
        <source>edge (side by side, as in a cube edge; default) or coaxial</source>
        <translation>edge (nebeneinander, wie in einer Würfelkante; Standard) oder coaxial</translation>
    </message>
    <message>
        <source>loops (semi-analytic, default) or ampere (the paper&apos;s sum)</source>
        <translation>loops (halbanalytisch, Standard) oder ampere (die Summe aus dem Artikel)</translation>
    </message>
    <message>
        <source>Ampere elements per coil (default 8000, the paper&apos;s)</source>
        <translation>Ampere-Elemente pro Spule (Standard 8000, wie im Artikel)</translation>
    </message>
    <message>
        <source>helix (default) or loops: the wire path</source>
        <translation>helix (Standard) oder loops: der Drahtverlauf</translation>
    </message>
    <message>
        <source>mu (the paper&apos;s effective permeability; default), physical or air</source>
        <translation>mu (effektive Permeabilität aus dem Artikel; Standard), physical oder air</translation>
    </message>
    <message>
        <source>Constant effective permeability (default: the coil&apos;s, 874)</source>
        <translation>Konstante effektive Permeabilität (Standard: die der Spule, 874)</translation>
    </message>
    <message>
        <source>mu(I) from a fit.json written by &apos;evmc forces calibrate&apos;</source>
        <translation>mu(I) aus einer von &apos;evmc forces calibrate&apos; geschriebenen fit.json</translation>
    </message>
    <message>
        <source>Threads (default: all cores)</source>
        <translation>Threads (Standard: alle Kerne)</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>&apos;%1&apos; kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: no &quot;coefficients&quot; array (a fit.json from &apos;evmc forces calibrate&apos;)</source>
        <translation>%1: kein Array &quot;coefficients&quot; (eine fit.json von &apos;evmc forces calibrate&apos;)</translation>
    </message>
    <message>
        <source>%1:%2:%3: not valid JSON: %4</source>
        <translation>%1:%2:%3: kein gültiges JSON: %4</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: expected a number</source>
        <translation>%1:%2:%3: coefficients: Zahl erwartet</translation>
    </message>
    <message>
        <source>--arrangement &apos;%1&apos; is not edge or coaxial</source>
        <translation>--arrangement &apos;%1&apos; ist weder edge noch coaxial</translation>
    </message>
    <message>
        <source>--method &apos;%1&apos; is not loops or ampere</source>
        <translation>--method &apos;%1&apos; ist weder loops noch ampere</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu, physical or air</source>
        <translation>--core &apos;%1&apos; ist nicht mu, physical oder air</translation>
    </message>
    <message>
        <source>--filament &apos;%1&apos; is not helix or loops</source>
        <translation>--filament &apos;%1&apos; ist weder helix noch loops</translation>
    </message>
    <message>
        <source>--threads &apos;%1&apos; is not a number of 0..256</source>
        <translation>--threads &apos;%1&apos; ist keine Zahl in 0..256</translation>
    </message>
    <message>
        <source>give --mu or --fit, not both</source>
        <translation>geben Sie --mu oder --fit an, nicht beides</translation>
    </message>
    <message>
        <source>at a gap of %1 mm: %2</source>
        <translation>bei einem Abstand von %1 mm: %2</translation>
    </message>
    <message>
        <source>Force between two coils over a range of gaps at one current (both coils at that current, like polarities). force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>Kraft zwischen zwei Spulen über einen Abstandsbereich bei einem Strom (beide Spulen mit diesem Strom, gleiche Polaritäten). force_N wirkt entlang der Linie von Spule 1 zu Spule 2: positiv ist abstoßend.</translation>
    </message>
    <message>
        <source>Gaps in mm: FROM:TO:STEP or a list (default 0.5:20:0.5)</source>
        <translation>Abstände in mm: FROM:TO:STEP oder eine Liste (Standard 0.5:20:0.5)</translation>
    </message>
    <message>
        <source>Current in A (default: the coil&apos;s, 1.2)</source>
        <translation>Strom in A (Standard: der der Spule, 1.2)</translation>
    </message>
    <message>
        <source>CSV output (default: standard output)</source>
        <translation>CSV-Ausgabe (Standard: Standardausgabe)</translation>
    </message>
    <message>
        <source>Plot of force against gap (.png or .pdf)</source>
        <translation>Diagramm der Kraft über dem Abstand (.png oder .pdf)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not FROM:TO:STEP or a list of millimetres</source>
        <translation>--gap &apos;%1&apos; ist weder FROM:TO:STEP noch eine Liste von Millimetern</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not a number of amperes</source>
        <translation>--current &apos;%1&apos; ist keine Stromstärke in Ampere</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s) by the %1 method in %2 s; wrote %3</source>
        <translation>
            <numerusform>%n Abstand mit der Methode %1 in %2 s; %3 geschrieben</numerusform>
            <numerusform>%n Abstände mit der Methode %1 in %2 s; %3 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>Force between two coils (%1, %2 A, core: %3)</source>
        <translation>Kraft zwischen zwei Spulen (%1, %2 A, Kern: %3)</translation>
    </message>
    <message>
        <source>gap (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <source>force (mN, &gt; 0 repels)</source>
        <translation>Kraft (mN, &gt; 0 abstoßend)</translation>
    </message>
    <message>
        <source>%1 method</source>
        <translation>Methode %1</translation>
    </message>
    <message>
        <source>Builds (or confirms up to date) a cached force table over gap x current, which the physics preview interpolates. Like polarities; force along coil 1 -&gt; coil 2.</source>
        <translation>Erstellt (oder bestätigt als aktuell) eine zwischengespeicherte Krafttabelle über Abstand x Strom, die die Physikvorschau interpoliert. Gleiche Polaritäten; Kraft entlang Spule 1 -&gt; Spule 2.</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5:20:0.5)</source>
        <translation>Abstände in mm (Standard 0.5:20:0.5)</translation>
    </message>
    <message>
        <source>Currents in A (default 0:1.2:0.05)</source>
        <translation>Ströme in A (Standard 0:1.2:0.05)</translation>
    </message>
    <message>
        <source>The table file (CSV)</source>
        <translation>Die Tabellendatei (CSV)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; needs at least two gaps in millimetres</source>
        <translation>--gap &apos;%1&apos; braucht mindestens zwei Abstände in Millimetern</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not FROM:TO:STEP or a list of amperes</source>
        <translation>--current &apos;%1&apos; ist weder FROM:TO:STEP noch eine Liste von Ampere-Werten</translation>
    </message>
    <message>
        <source>forces table needs --out FILE</source>
        <translation>forces table braucht --out FILE</translation>
    </message>
    <message>
        <source>cannot save the table: %1</source>
        <translation>die Tabelle kann nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Built %1 (%2 gaps x %3 currents) in %4 s</source>
        <translation>%1 erstellt (%2 Abstände x %3 Ströme) in %4 s</translation>
    </message>
    <message>
        <source>%1 is up to date (%2 gaps x %3 currents); checked in %4 s</source>
        <translation>%1 ist aktuell (%2 Abstände x %3 Ströme); geprüft in %4 s</translation>
    </message>
    <message>
        <source>Usage: evmc forces &lt;subcommand&gt; [options] (&apos;evmc forces &lt;subcommand&gt; --help&apos; for its options)</source>
        <translation>Aufruf: evmc forces &lt;Unterbefehl&gt; [Optionen] (&apos;evmc forces &lt;Unterbefehl&gt; --help&apos; für dessen Optionen)</translation>
    </message>
    <message>
        <source>force over a range of gaps at one current (CSV, plot)</source>
        <translation>Kraft über einen Abstandsbereich bei einem Strom (CSV, Diagramm)</translation>
    </message>
    <message>
        <source>fit mu(I) to measured forces (CSV: current_A, gap_mm, force_N, trial)</source>
        <translation>mu(I) an gemessene Kräfte anpassen (CSV: current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>the Ampere sum against the loop method at 10, 40, 160 elements per turn</source>
        <translation>die Ampere-Summe im Vergleich zur Schleifenmethode bei 10, 40, 160 Elementen pro Windung</translation>
    </message>
    <message>
        <source>build the cached gap x current force table the preview reads</source>
        <translation>die zwischengespeicherte Krafttabelle (Abstand x Strom) erstellen, die die Vorschau liest</translation>
    </message>
    <message>
        <source>write a synthetic measurement file for trying calibrate</source>
        <translation>eine synthetische Messdatei zum Ausprobieren von calibrate schreiben</translation>
    </message>
    <message>
        <source>Image file to write (PNG, JPEG, ...).</source>
        <translation>Zu schreibende Bilddatei (PNG, JPEG, ...).</translation>
    </message>
    <message>
        <source>Image size, default 1024x768.</source>
        <translation>Bildgröße, Standard 1024x768.</translation>
    </message>
    <message>
        <source>Label every cube with its ID.</source>
        <translation>Jeden Würfel mit seiner ID beschriften.</translation>
    </message>
    <message>
        <source>Label the magnets with their IDs.</source>
        <translation>Die Magnete mit ihren IDs beschriften.</translation>
    </message>
    <message>
        <source>proxy or detailed (default).</source>
        <translation>proxy oder detailed (Standard).</translation>
    </message>
    <message>
        <source>Usage: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</source>
        <translation>Aufruf: evmc render DATEI --out BILD [--size BxH] [--ids] [--magnets] [--fidelity proxy|detailed]</translation>
    </message>
    <message>
        <source>Renders a project, script or shape with the application&apos;s renderer (needs a display, e.g. xvfb-run).</source>
        <translation>Rendert ein Projekt, Skript oder eine Form mit dem Renderer der Anwendung (braucht ein Display, z. B. xvfb-run).</translation>
    </message>
    <message>
        <source>render takes one FILE (see &apos;evmc render --help&apos;)</source>
        <translation>render erwartet eine DATEI (siehe &apos;evmc render --help&apos;)</translation>
    </message>
    <message>
        <source>render needs --out IMAGE</source>
        <translation>render braucht --out BILD</translation>
    </message>
    <message>
        <source>--size &apos;%1&apos; is not WxH with each side in 16..8192</source>
        <translation>--size &apos;%1&apos; ist nicht BxH mit Seiten in 16..8192</translation>
    </message>
    <message>
        <source>--fidelity &apos;%1&apos; is neither proxy nor detailed</source>
        <translation>--fidelity &apos;%1&apos; ist weder proxy noch detailed</translation>
    </message>
    <message>
        <source>cannot tell the image format of &apos;%1&apos; (use .png, .jpg, ...)</source>
        <translation>das Bildformat von &apos;%1&apos; ist unbekannt (.png, .jpg, ... verwenden)</translation>
    </message>
    <message numerus="yes">
        <source>wrote %1 (%2x%3, %n cube(s))</source>
        <translation>
            <numerusform>%1 geschrieben (%2x%3, %n Würfel)</numerusform>
            <numerusform>%1 geschrieben (%2x%3, %n Würfel)</numerusform>
        </translation>
    </message>
    <message>
        <source>Number of cubes (a solid block), default 1000.</source>
        <translation>Anzahl der Würfel (ein massiver Block), Standard 1000.</translation>
    </message>
    <message>
        <source>Frames to time, default 100.</source>
        <translation>Zu messende Bilder, Standard 100.</translation>
    </message>
    <message>
        <source>Frame size, default 1280x800.</source>
        <translation>Bildgröße, Standard 1280x800.</translation>
    </message>
    <message>
        <source>--cubes &apos;%1&apos; is not a number in 1..1000000</source>
        <translation>--cubes &apos;%1&apos; ist keine Zahl in 1..1000000</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not a number in 1..100000</source>
        <translation>--frames &apos;%1&apos; ist keine Zahl in 1..100000</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3 duty %4 (%5)</source>
        <translation>Würfel %1 Magnet %2 Polarität %3 Tastgrad %4 (%5)</translation>
    </message>
    <message>
        <source>word %1 (%2)</source>
        <translation>Wort %1 (%2)</translation>
    </message>
    <message>
        <source>no word: cube ID above 511</source>
        <translation>kein Wort: Würfel-ID über 511</translation>
    </message>
    <message>
        <source>pivot (180 degrees)</source>
        <translation>Schwenk (180 Grad)</translation>
    </message>
    <message>
        <source>traversal (90 degrees)</source>
        <translation>Traverse (90 Grad)</translation>
    </message>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>Würfel %1 um %2 %3</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>auf Würfel %1</translation>
    </message>
    <message>
        <source>Replays a script on the motion rules and prints, per maneuver, the request, the resolved kind, pivot and destination cells, and each phase&apos;s magnet assignments with their encoded commands. An illegal step is reported with its number after the steps that ran; the exit code is then 1.</source>
        <translation>Spielt ein Skript nach den Bewegungsregeln nach und gibt pro Manöver die Anforderung, die ermittelte Art, Drehpunkt- und Zielzelle sowie die Magnetbelegung jeder Phase mit den kodierten Befehlen aus. Ein unzulässiger Schritt wird mit seiner Nummer nach den ausgeführten Schritten gemeldet; der Exit-Code ist dann 1.</translation>
    </message>
    <message>
        <source>Script (.json) or shape (.json, .csv) file</source>
        <translation>Skript- (.json) oder Formdatei (.json, .csv)</translation>
    </message>
    <message>
        <source>Output format: text, json or csv (default text)</source>
        <translation>Ausgabeformat: text, json oder csv (Standard text)</translation>
    </message>
    <message>
        <source>run-script takes one FILE (see &apos;evmc run-script --help&apos;)</source>
        <translation>run-script erwartet ein Argument FILE (siehe &apos;evmc run-script --help&apos;)</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not text, json or csv</source>
        <translation>--format &apos;%1&apos; ist nicht text, json oder csv</translation>
    </message>
    <message>
        <source>step %1 (%2, line %3) is illegal: %4</source>
        <translation>Schritt %1 (%2, Zeile %3) ist unzulässig: %4</translation>
    </message>
    <message>
        <source>Script: %1 (%2 cubes, %3 maneuvers)</source>
        <translation>Skript: %1 (%2 Würfel, %3 Manöver)</translation>
    </message>
    <message>
        <source>Step %1 at %2 s: %3</source>
        <translation>Schritt %1 bei %2 s: %3</translation>
    </message>
    <message>
        <source>%1 on cube %2 (pivot cell %3), caught by cube %4; cell %5 -&gt; %6</source>
        <translation>%1 auf Würfel %2 (Drehpunktzelle %3), gefangen von Würfel %4; Zelle %5 -&gt; %6</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 s)</translation>
    </message>
    <message>
        <source>Release (all off)</source>
        <translation>Freigabe (alle aus)</translation>
    </message>
    <message>
        <source>%1 of %2 maneuvers ran, %3 s in all.</source>
        <translation>%1 von %2 Manövern ausgeführt, insgesamt %3 s.</translation>
    </message>
    <message>
        <source>Usage: evmc check FILE...</source>
        <translation>Aufruf: evmc check FILE...</translation>
    </message>
    <message>
        <source>Validates shape and script files (.json, .csv) and reports every error with its file, line, column and field. A script is also replayed, so an illegal maneuver is reported too.</source>
        <translation>Prüft Form- und Skriptdateien (.json, .csv) und meldet jeden Fehler mit Datei, Zeile, Spalte und Feld. Ein Skript wird außerdem nachgespielt, sodass auch ein unzulässiges Manöver gemeldet wird.</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n error(s)</source>
        <translation>
            <numerusform>%1: %n Fehler</numerusform>
            <numerusform>%1: %n Fehler</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: step %2 of %3 is illegal</source>
        <translation>%1: Schritt %2 von %3 ist unzulässig</translation>
    </message>
    <message>
        <source>%1: OK (%2 cubes, %3 maneuvers)</source>
        <translation>%1: OK (%2 Würfel, %3 Manöver)</translation>
    </message>
    <message>
        <source>Serial port or pty path</source>
        <translation>Serielle Schnittstelle oder pty-Pfad</translation>
    </message>
    <message>
        <source>Start at once instead of waiting for the button</source>
        <translation>Sofort starten, statt auf die Taste zu warten</translation>
    </message>
    <message>
        <source>Write every frame sent and received, with times, to FILE</source>
        <translation>Jeden gesendeten und empfangenen Frame mit Zeitstempel in FILE schreiben</translation>
    </message>
    <message>
        <source>Baud rate (default 115200)</source>
        <translation>Baudrate (Standard 115200)</translation>
    </message>
    <message>
        <source>Send only maneuver N (1-based)</source>
        <translation>Nur Manöver N senden (ab 1 gezählt)</translation>
    </message>
    <message>
        <source>Leave DTR low (no reset of a Nano on open)</source>
        <translation>DTR auf low lassen (kein Zurücksetzen eines Nano beim Öffnen)</translation>
    </message>
    <message>
        <source>Seconds to wait for the first answer (default 4)</source>
        <translation>Sekunden Wartezeit auf die erste Antwort (Standard 4)</translation>
    </message>
    <message>
        <source>stream needs --port PATH and --script FILE (see &apos;evmc stream --help&apos;)</source>
        <translation>stream braucht --port PATH und --script FILE (siehe &apos;evmc stream --help&apos;)</translation>
    </message>
    <message>
        <source>--baud &apos;%1&apos; is not a positive number</source>
        <translation>--baud &apos;%1&apos; ist keine positive Zahl</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step number (1, 2, ...)</source>
        <translation>--step &apos;%1&apos; ist keine Schrittnummer (1, 2, ...)</translation>
    </message>
    <message>
        <source>--boot-wait &apos;%1&apos; is not a number of seconds up to 60</source>
        <translation>--boot-wait &apos;%1&apos; ist keine Sekundenzahl bis 60</translation>
    </message>
    <message>
        <source>%1: the script has no magnet commands to send</source>
        <translation>%1: das Skript hat keine Magnetbefehle zu senden</translation>
    </message>
    <message>
        <source>Transmitter on %1 answered; sending %2 commands in %3 slots of %4 ms (%5 s).</source>
        <translation>Sender an %1 hat geantwortet; sende %2 Befehle in %3 Slots zu %4 ms (%5 s).</translation>
    </message>
    <message>
        <source>Armed: press the transmitter&apos;s trigger button to start.</source>
        <translation>Scharf geschaltet: Drücken Sie zum Starten die Auslösetaste des Senders.</translation>
    </message>
    <message>
        <source>slot %1 of %2, %3 of %4 commands uploaded</source>
        <translation>Slot %1 von %2, %3 von %4 Befehlen hochgeladen</translation>
    </message>
    <message>
        <source>interrupted: aborting, every magnet off</source>
        <translation>unterbrochen: Abbruch, alle Magnete aus</translation>
    </message>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>gemessener Mittelwert +- 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>gemessen (roh)</translation>
    </message>
    <message>
        <source>plot file &apos;%1&apos; must end in .png or .pdf</source>
        <translation>die Diagrammdatei &apos;%1&apos; muss auf .png oder .pdf enden</translation>
    </message>
    <message>
        <source>no display: this command needs an X or Wayland display for OpenGL (for example run it under xvfb-run)</source>
        <translation>kein Display: dieser Befehl braucht ein X- oder Wayland-Display für OpenGL (zum Beispiel unter xvfb-run ausführen)</translation>
    </message>
    <message>
        <source>Show an electromagnet coil&apos;s resistance, wire length, mass, power and time constant</source>
        <translation>Widerstand, Drahtlänge, Masse, Leistung und Zeitkonstante einer Elektromagnetspule anzeigen</translation>
    </message>
    <message>
        <source>Least-squares fit of the effective permeability mu(I) = c0 + c1 I + ... to measured forces (CSV columns current_A, gap_mm, force_N, trial; force_N the magnitude), with residuals, compared with the physical core model. The air-core force comes from --method (default loops).</source>
        <translation>Kleinste-Quadrate-Anpassung der effektiven Permeabilität mu(I) = c0 + c1 I + ... an gemessene Kräfte (CSV-Spalten current_A, gap_mm, force_N, trial; force_N ist der Betrag), mit Residuen, verglichen mit dem physikalischen Kernmodell. Die Kraft ohne Kern ergibt sich aus --method (Standard loops).</translation>
    </message>
    <message>
        <source>Measured forces</source>
        <translation>Gemessene Kräfte</translation>
    </message>
    <message>
        <source>Degree of mu(I) (default 2)</source>
        <translation>Grad von mu(I) (Standard 2)</translation>
    </message>
    <message>
        <source>The fit (JSON; &apos;forces sweep --fit&apos; reads it)</source>
        <translation>Die Anpassung (JSON; &apos;forces sweep --fit&apos; liest sie)</translation>
    </message>
    <message>
        <source>Plot like the paper&apos;s force figure (.png or .pdf)</source>
        <translation>Diagramm wie die Kraftabbildung im Artikel (.png oder .pdf)</translation>
    </message>
    <message>
        <source>forces calibrate takes one MEASURED.csv</source>
        <translation>forces calibrate erwartet eine MEASURED.csv</translation>
    </message>
    <message>
        <source>--degree &apos;%1&apos; is not a whole number of 0..6</source>
        <translation>--degree &apos;%1&apos; ist keine ganze Zahl in 0..6</translation>
    </message>
    <message>
        <source>%1: %2 rows, %3 currents</source>
        <translation>%1: %2 Zeilen, %3 Ströme</translation>
    </message>
    <message>
        <source>mu(I) = %1</source>
        <translation>mu(I) = %1</translation>
    </message>
    <message>
        <source>Weighted least squares: each row by 1 / sigma_N^2, its stated uncertainty</source>
        <translation>Gewichtete kleinste Quadrate: jede Zeile mit 1 / sigma_N^2, ihrer angegebenen Unsicherheit</translation>
    </message>
    <message>
        <source>mu(%1 A) = %2; rms residual %3 mN; R^2 = %4</source>
        <translation>mu(%1 A) = %2; RMS-Residuum %3 mN; R^2 = %4</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>Force vs current at %1 mm</source>
        <translation>Kraft über Strom bei %1 mm</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>Strom (A)</translation>
    </message>
    <message>
        <source>Force vs gap at %1 A</source>
        <translation>Kraft über Abstand bei %1 A</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>Kraft (mN)</translation>
    </message>
    <message>
        <source>fitted mu(I)</source>
        <translation>angepasstes mu(I)</translation>
    </message>
    <message>
        <source>physical core model</source>
        <translation>physikalisches Kernmodell</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against the semi-analytic loop method at several elements per turn (air core, like polarities, 1 A). The paper used 10 per turn; 160 per turn on the paper&apos;s coil sums 16 billion pairs per gap and takes seconds.</source>
        <translation>Die Ampere-Summe aus dem Artikel im Vergleich zur halbanalytischen Schleifenmethode bei mehreren Elementzahlen pro Windung (ohne Kern, gleiche Polaritäten, 1 A). Der Artikel verwendete 10 pro Windung; 160 pro Windung summieren bei der Spule aus dem Artikel 16 Milliarden Paare pro Abstand und dauern Sekunden.</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5,1,2,5,10,20)</source>
        <translation>Abstände in mm (Standard 0.5,1,2,5,10,20)</translation>
    </message>
    <message>
        <source>Elements per turn (default 10,40,160)</source>
        <translation>Elemente pro Windung (Standard 10,40,160)</translation>
    </message>
    <message>
        <source>CSV output</source>
        <translation>CSV-Ausgabe</translation>
    </message>
    <message>
        <source>Plot of the error against elements per turn (.png or .pdf)</source>
        <translation>Diagramm des Fehlers über den Elementen pro Windung (.png oder .pdf)</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a list of whole numbers</source>
        <translation>--per-turn &apos;%1&apos; ist keine Liste ganzer Zahlen</translation>
    </message>
    <message>
        <source>--per-turn %1: need whole numbers of 3 or more, at most 2 million elements per coil</source>
        <translation>--per-turn %1: ganze Zahlen ab 3 nötig, höchstens 2 Millionen Elemente pro Spule</translation>
    </message>
    <message>
        <source>gap_mm      loops_N</source>
        <translation>gap_mm      loops_N</translation>
    </message>
    <message>
        <source>   %1/turn: error</source>
        <translation>   %1/Windung: Fehler</translation>
    </message>
    <message>
        <source>gap %1 mm</source>
        <translation>Abstand %1 mm</translation>
    </message>
    <message>
        <source>(the paper: 10 elements per turn)</source>
        <translation>(Artikel: 10 Elemente pro Windung)</translation>
    </message>
    <message>
        <source>Ampere sum against the loop method</source>
        <translation>Ampere-Summe im Vergleich zur Schleifenmethode</translation>
    </message>
    <message>
        <source>elements per turn</source>
        <translation>Elemente pro Windung</translation>
    </message>
    <message>
        <source>|error| (%)</source>
        <translation>|Fehler| (%)</translation>
    </message>
    <message>
        <source>the paper: 10 per turn</source>
        <translation>Artikel: 10 pro Windung</translation>
    </message>
    <message>
        <source>Random seed (default 1)</source>
        <translation>Zufallsstartwert (Standard 1)</translation>
    </message>
    <message>
        <source>Relative noise SD (default 0.03)</source>
        <translation>Relative Standardabweichung des Rauschens (Standard 0.03)</translation>
    </message>
    <message>
        <source>Absolute noise SD in N (default 2e-5)</source>
        <translation>Absolute Standardabweichung des Rauschens in N (Standard 2e-5)</translation>
    </message>
    <message>
        <source>--seed, --noise and --floor take non-negative numbers</source>
        <translation>--seed, --noise und --floor erwarten nichtnegative Zahlen</translation>
    </message>
    <message>
        <source>forces synthesize needs --out FILE</source>
        <translation>forces synthesize braucht --out FILE</translation>
    </message>
    <message>
        <source>Wrote %1 (synthetic)</source>
        <translation>%1 geschrieben (synthetisch)</translation>
    </message>
    <message>
        <source>Simulate a script&apos;s maneuvers physically (ODE, magnet forces) and report the outcome</source>
        <translation>Die Manöver eines Skripts physikalisch simulieren (ODE, Magnetkräfte) und das Ergebnis melden</translation>
    </message>
    <message>
        <source>Monte Carlo, %1: %2 trials per maneuver type, misalignment up to %3 mm, current x %4</source>
        <translation>Monte Carlo, %1: %2 Versuche pro Manövertyp, Fehlausrichtung bis %3 mm, Strom x %4</translation>
    </message>
    <message>
        <source>%1/%2 caught (%3 %)</source>
        <translation>%1/%2 gefangen (%3 %)</translation>
    </message>
    <message>
        <source>Simulates a script&apos;s maneuvers physically (ODE rigid bodies driven by the magnet forces of the force model, switched by the phase schedule) and reports per maneuver whether the cube was caught, or why not, and how long it took. Exit code 3 when a maneuver fails.</source>
        <translation>Simuliert die Manöver eines Skripts physikalisch (ODE-Starrkörper, angetrieben von den Magnetkräften des Kraftmodells, geschaltet nach dem Phasenplan) und meldet pro Manöver, ob der Würfel gefangen wurde oder warum nicht und wie lange es dauerte. Exit-Code 3, wenn ein Manöver fehlschlägt.</translation>
    </message>
    <message>
        <source>Script (.json)</source>
        <translation>Skript (.json)</translation>
    </message>
    <message>
        <source>Simulate only step K (1-based)</source>
        <translation>Nur Schritt K simulieren (ab 1 gezählt)</translation>
    </message>
    <message>
        <source>Simulate every step (the default)</source>
        <translation>Alle Schritte simulieren (Standard)</translation>
    </message>
    <message>
        <source>Environment: microgravity, airtable or gravity (default microgravity)</source>
        <translation>Umgebung: microgravity, airtable oder gravity (Standard microgravity)</translation>
    </message>
    <message>
        <source>Cubes not in a maneuver: free, anchored or auto (free up to 3 cubes; default)</source>
        <translation>Würfel, die an keinem Manöver beteiligt sind: free, anchored oder auto (free bis 3 Würfel; Standard)</translation>
    </message>
    <message>
        <source>Write the telemetry as CSV</source>
        <translation>Die Telemetrie als CSV schreiben</translation>
    </message>
    <message>
        <source>Plot hinge angle over time (.png or .pdf)</source>
        <translation>Scharnierwinkel über der Zeit darstellen (.png oder .pdf)</translation>
    </message>
    <message>
        <source>Monte Carlo success rates with N trials per maneuver type</source>
        <translation>Monte-Carlo-Erfolgsraten mit N Versuchen pro Manövertyp</translation>
    </message>
    <message>
        <source>Largest magnet misalignment, mm (default 0.6; --margins)</source>
        <translation>Größte Fehlausrichtung der Magnete, mm (Standard 0.6; --margins)</translation>
    </message>
    <message>
        <source>Scale every magnet current (default 1)</source>
        <translation>Faktor für jeden Magnetstrom (Standard 1)</translation>
    </message>
    <message>
        <source>Also run the 2-link pendulum model and compare angles</source>
        <translation>Zusätzlich das 2-Glieder-Pendelmodell rechnen und die Winkel vergleichen</translation>
    </message>
    <message>
        <source>--env &apos;%1&apos; is not microgravity, airtable or gravity</source>
        <translation>--env &apos;%1&apos; ist nicht microgravity, airtable oder gravity</translation>
    </message>
    <message>
        <source>--structure &apos;%1&apos; is not free, anchored or auto</source>
        <translation>--structure &apos;%1&apos; ist nicht free, anchored oder auto</translation>
    </message>
    <message>
        <source>--current-scale &apos;%1&apos; is not a number from 0 to 2</source>
        <translation>--current-scale &apos;%1&apos; ist keine Zahl von 0 bis 2</translation>
    </message>
    <message>
        <source>--launch-pulse &apos;%1&apos; is not a duration in seconds (0 to 10)</source>
        <translation>--launch-pulse &apos;%1&apos; ist keine Dauer in Sekunden (0 bis 10)</translation>
    </message>
    <message>
        <source>--margins &apos;%1&apos; is not a number of trials (1 to 100000)</source>
        <translation>--margins &apos;%1&apos; ist keine Anzahl von Versuchen (1 bis 100000)</translation>
    </message>
    <message>
        <source>--misalignment-mm &apos;%1&apos; is not a length from 0 to 5 mm</source>
        <translation>--misalignment-mm &apos;%1&apos; ist keine Länge von 0 bis 5 mm</translation>
    </message>
    <message>
        <source>simulate takes one FILE, or --paper-table or --margins N (see &apos;evmc simulate --help&apos;)</source>
        <translation>simulate erwartet ein Argument FILE oder --paper-table oder --margins N (siehe &apos;evmc simulate --help&apos;)</translation>
    </message>
    <message>
        <source>--step and --all exclude each other</source>
        <translation>--step und --all schließen sich gegenseitig aus</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step of %2 (1 to %3)</source>
        <translation>--step &apos;%1&apos; ist kein Schritt von %2 (1 bis %3)</translation>
    </message>
    <message>
        <source>%1: %2 cubes, %3, %4 step(s) simulated</source>
        <translation>%1: %2 Würfel, %3, %4 Schritt(e) simuliert</translation>
    </message>
    <message>
        <source>step %1: cube %2 %3: %4</source>
        <translation>Schritt %1: Würfel %2 %3: %4</translation>
    </message>
    <message>
        <source>caught at %1 s (swing %2 s, arrived at %3 deg/s)</source>
        <translation>gefangen bei %1 s (Schwung %2 s, Ankunft mit %3 deg/s)</translation>
    </message>
    <message>
        <source>%1 s simulated in %2 s (real-time factor %3)</source>
        <translation>%1 s simuliert in %2 s (Echtzeitfaktor %3)</translation>
    </message>
    <message>
        <source>pendulum: %1</source>
        <translation>Pendel: %1</translation>
    </message>
    <message>
        <source>2-link pendulum: arrives at %1 s (ODE %2 s); angle RMS difference %3 deg over %4 samples</source>
        <translation>2-Glieder-Pendel: Ankunft bei %1 s (ODE %2 s); RMS-Winkeldifferenz %3 deg über %4 Abtastwerte</translation>
    </message>
    <message>
        <source>Hinge angle: %1</source>
        <translation>Scharnierwinkel: %1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>Scharnierwinkel (Grad)</translation>
    </message>
    <message>
        <source>Plan maneuvers from a start shape to a target shape (or a SpOC-3 problem)</source>
        <translation>Manöver von einer Startform zu einer Zielform planen (oder ein SpOC-3-Problem)</translation>
    </message>
    <message>
        <source>--elements &apos;%1&apos; is not a whole number of 3 to 2,000,000</source>
        <translation>--elements &apos;%1&apos; ist keine ganze Zahl von 3 bis 2.000.000</translation>
    </message>
    <message>
        <source>Measurements to draw on the plot (CSV as for calibrate; rows at --current)</source>
        <translation>Messwerte, die ins Diagramm eingezeichnet werden (CSV wie bei calibrate; Zeilen bei --current)</translation>
    </message>
    <message>
        <source>note: %1 has no rows at %2 A</source>
        <translation>Hinweis: %1 hat keine Zeilen bei %2 A</translation>
    </message>
    <message>
        <source>force (mN; measured: magnitude)</source>
        <translation>Kraft (mN; gemessen: Betrag)</translation>
    </message>
    <message>
        <source>reached the target</source>
        <translation>Ziel erreicht</translation>
    </message>
    <message>
        <source>stopped at the move cap</source>
        <translation>an der Manöver-Obergrenze angehalten</translation>
    </message>
    <message>
        <source>stuck: found no legal way on</source>
        <translation>festgefahren: kein zulässiger Weg weiter gefunden</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>fehlerhafte Eingabe</translation>
    </message>
    <message>
        <source>Target placed at translation %1</source>
        <translation>Ziel mit Verschiebung %1 platziert</translation>
    </message>
    <message>
        <source>Parallel: %1 rounds for %2 maneuvers (at most %3 at once); %4 radio messages at 20 ms; %5 s one by one, %6 s in rounds</source>
        <translation>Parallel: %1 Runden für %2 Manöver (höchstens %3 gleichzeitig); %4 Funknachrichten zu 20 ms; %5 s einzeln, %6 s in Runden</translation>
    </message>
    <message>
        <source>Plans maneuvers from a start configuration to a target shape with the same number of cubes. Every maneuver is legal under the motion rules and the cubes stay face-connected. The plan is written as a script. Exit code 0 when the plan reaches the target, 3 when it stops short (the script is still written and the overlap reported).</source>
        <translation>Plant Manöver von einer Startkonfiguration zu einer Zielform mit derselben Anzahl Würfel. Jedes Manöver ist nach den Bewegungsregeln zulässig, und die Würfel bleiben flächenverbunden. Der Plan wird als Skript geschrieben. Exit-Code 0, wenn der Plan das Ziel erreicht, 3, wenn er vorher endet (das Skript wird trotzdem geschrieben und die Überdeckung gemeldet).</translation>
    </message>
    <message>
        <source>Start shape or script (its initial cubes)</source>
        <translation>Startform oder Skript (dessen Anfangswürfel)</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>Zielform</translation>
    </message>
    <message>
        <source>Place the target where it overlaps the start most</source>
        <translation>Das Ziel dort platzieren, wo es den Start am stärksten überdeckt</translation>
    </message>
    <message>
        <source>A target cell needs a cube of its type</source>
        <translation>Eine Zielzelle braucht einen Würfel ihres Typs</translation>
    </message>
    <message>
        <source>At most N maneuvers</source>
        <translation>Höchstens N Manöver</translation>
    </message>
    <message>
        <source>Write the plan as a script to FILE</source>
        <translation>Den Plan als Skript in FILE schreiben</translation>
    </message>
    <message>
        <source>Plan a SpOC-3 problem (DIR with initial.csv, target.csv)</source>
        <translation>Ein SpOC-3-Problem planen (DIR mit initial.csv, target.csv)</translation>
    </message>
    <message>
        <source>Write SpOC-3&apos;s decision vector to FILE</source>
        <translation>Den SpOC-3-Entscheidungsvektor in FILE schreiben</translation>
    </message>
    <message>
        <source>plan takes no positional arguments (see &apos;evmc plan --help&apos;)</source>
        <translation>plan erwartet keine Positionsargumente (siehe &apos;evmc plan --help&apos;)</translation>
    </message>
    <message>
        <source>plan needs --out PLAN.json</source>
        <translation>plan braucht --out PLAN.json</translation>
    </message>
    <message>
        <source>--cap &apos;%1&apos; is not a positive whole number</source>
        <translation>--cap &apos;%1&apos; ist keine positive ganze Zahl</translation>
    </message>
    <message>
        <source>--spoc3 replaces --from and --to</source>
        <translation>--spoc3 ersetzt --from und --to</translation>
    </message>
    <message>
        <source>cannot read the SpOC-3 problem in %1</source>
        <translation>das SpOC-3-Problem in %1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>--chromosome needs --spoc3</source>
        <translation>--chromosome braucht --spoc3</translation>
    </message>
    <message>
        <source>plan needs --from A and --to B, or --spoc3 DIR</source>
        <translation>plan braucht --from A und --to B oder --spoc3 DIR</translation>
    </message>
    <message>
        <source>processor time: %1 ms per frame (all threads)</source>
        <translation>Prozessorzeit: %1 ms pro Bild (alle Threads)</translation>
    </message>
    <message>
        <source>--plot %1: the file must end in .png or .pdf</source>
        <translation>--plot %1: die Datei muss auf .png oder .pdf enden</translation>
    </message>
    <message>
        <source>step %1 (cube %2): %3</source>
        <translation>Schritt %1 (Würfel %2): %3</translation>
    </message>
    <message>
        <source>Air table: linear air drag per cube, N s/m (default 0)</source>
        <translation>Lufttisch: linearer Luftwiderstand pro Würfel, N s/m (Standard 0)</translation>
    </message>
    <message>
        <source>--air-drag &apos;%1&apos; is not a drag coefficient from 0 to 10 N s/m</source>
        <translation>--air-drag &apos;%1&apos; ist kein Widerstandskoeffizient von 0 bis 10 N s/m</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: %1</source>
        <translation>Punktmassenmodell des Artikels: %1</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: arrives at %1 s</source>
        <translation>Punktmassenmodell des Artikels: Ankunft bei %1 s</translation>
    </message>
    <message>
        <source>%1 has no maneuvers to simulate (a shape, not a script)</source>
        <translation>%1 enthält keine Manöver zum Simulieren (eine Form, kein Skript)</translation>
    </message>
    <message>
        <source>--time &apos;%1&apos; is not a number of seconds between 0 and 86400</source>
        <translation>--time &apos;%1&apos; ist keine Sekundenzahl zwischen 0 und 86400</translation>
    </message>
    <message>
        <source>block (default, a solid block), plate (one layer) or tree (random, every cube seen).</source>
        <translation>block (Standard, ein massiver Block), plate (eine Lage) oder tree (zufällig, jeder Würfel sichtbar).</translation>
    </message>
    <message>
        <source>Usage: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</source>
        <translation>Aufruf: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</translation>
    </message>
    <message>
        <source>Times the renderer on N cubes, one of them turning as in an animation, and prints milliseconds per frame (needs a display, e.g. xvfb-run).</source>
        <translation>Misst den Renderer mit N Würfeln, von denen sich einer wie in einer Animation dreht, und gibt Millisekunden pro Bild aus (braucht eine Anzeige, z. B. xvfb-run).</translation>
    </message>
    <message>
        <source>--shape &apos;%1&apos; is none of block, plate, tree</source>
        <translation>--shape &apos;%1&apos; ist weder block noch plate noch tree</translation>
    </message>
    <message>
        <source>%1 cubes (%2, %3 drawn), %4, %5 frames at %6x%7 on %8: %9 ms per frame (%10 frames per second)</source>
        <translation>%1 Würfel (%2, %3 gezeichnet), %4, %5 Bilder bei %6x%7 auf %8: %9 ms pro Bild (%10 Bilder pro Sekunde)</translation>
    </message>
    <message>
        <source>%1 triangles in %2 draw calls per frame</source>
        <translation>%1 Dreiecke in %2 Zeichenaufrufen pro Bild</translation>
    </message>
    <message>
        <source>%1: the gap %2 mm is out of range (above 0, up to %3 mm)</source>
        <translation>%1: der Abstand %2 mm liegt außerhalb des Bereichs (über 0, bis %3 mm)</translation>
    </message>
    <message>
        <source>%1: the current %2 A is out of range (-%3 to %3 A)</source>
        <translation>%1: der Strom %2 A liegt außerhalb des Bereichs (-%3 bis %3 A)</translation>
    </message>
    <message>
        <source>the computation gave a value that is not a finite number; nothing was written</source>
        <translation>die Rechnung ergab einen Wert, der keine endliche Zahl ist; nichts wurde geschrieben</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: %4 is out of range (at most 1e9 either way)</source>
        <translation>%1:%2:%3: coefficients: %4 liegt außerhalb des Bereichs (höchstens 1e9 in jede Richtung)</translation>
    </message>
    <message>
        <source>%1: %2 coefficients; a fit has at most 7 (degree 6)</source>
        <translation>%1: %2 Koeffizienten; ein Fit hat höchstens 7 (Grad 6)</translation>
    </message>
    <message>
        <source>--mu &apos;%1&apos; is not a number above 0, up to 1e6</source>
        <translation>--mu &apos;%1&apos; ist keine Zahl über 0 bis 1e6</translation>
    </message>
    <message>
        <source>Plan: %1; %2 maneuvers (%3 pivots, %4 traversals); %5 of %6 cubes on the target (%7 %); %8 s processor time, %9 s wall clock (%10)</source>
        <translation>Plan: %1; %2 Manöver (%3 Schwenks, %4 Überquerungen); %5 von %6 Würfeln am Ziel (%7 %); %8 s Prozessorzeit, %9 s Echtzeit (%10)</translation>
    </message>
    <message>
        <source>Shortened from %1 maneuvers, the first complete plan</source>
        <translation>Gekürzt von %1 Manövern, dem ersten vollständigen Plan</translation>
    </message>
    <message>
        <source>short: the commands and -1; full: padded with -1 to the evaluator&apos;s 2 x cap + 1 entries (default short)</source>
        <translation>short: die Befehle und -1; full: mit -1 aufgefüllt auf die 2 x Obergrenze + 1 Einträge des Evaluators (Standard short)</translation>
    </message>
    <message>
        <source>The whole budget in processor seconds, building the plan and shortening it (default 20; 240 with --spoc3)</source>
        <translation>Das gesamte Budget in Prozessorsekunden, für Aufbau und Kürzung des Plans (Standard 20; 240 mit --spoc3)</translation>
    </message>
    <message>
        <source>Seed of the planner&apos;s random choices (default 1); attempts still stop on processor time, so plans can differ a little between runs</source>
        <translation>Startwert der Zufallsentscheidungen des Planers (Standard 1); Versuche enden weiterhin nach Prozessorzeit, daher können Pläne zwischen Läufen leicht abweichen</translation>
    </message>
    <message>
        <source>--seed &apos;%1&apos; is not a positive whole number</source>
        <translation>--seed &apos;%1&apos; ist keine positive ganze Zahl</translation>
    </message>
    <message>
        <source>--chromosome-format &apos;%1&apos; is not short or full</source>
        <translation>--chromosome-format &apos;%1&apos; ist weder short noch full</translation>
    </message>
    <message>
        <source>--chromosome-format needs --chromosome</source>
        <translation>--chromosome-format braucht --chromosome</translation>
    </message>
    <message>
        <source>the command cap of SpOC-3 problem &apos;%1&apos; is not known (no problem.json): give --cap N</source>
        <translation>die Befehlsobergrenze des SpOC-3-Problems &apos;%1&apos; ist nicht bekannt (keine problem.json): --cap N angeben</translation>
    </message>
    <message>
        <source>--from %1, --to %2</source>
        <translation>--from %1, --to %2</translation>
    </message>
    <message>
        <source>SpOC-3 %1: %2 of %3 commands, %4 of %5 cubes placed; %6 score %7, fitness %8</source>
        <translation>SpOC-3 %1: %2 von %3 Befehlen, %4 von %5 Würfeln platziert; %6 Punktzahl %7, Fitness %8</translation>
    </message>
    <message>
        <source>official</source>
        <translation>offizielle</translation>
    </message>
    <message>
        <source>unofficial (no problem.json)</source>
        <translation>inoffizielle (keine problem.json)</translation>
    </message>
    <message>
        <source>cannot draw the image %1</source>
        <translation>das Bild %1 kann nicht gezeichnet werden</translation>
    </message>
    <message>
        <source>The paper&apos;s cases on schedules of the paper&apos;s lengths (the paper&apos;s numbers: 1.53 s, 1.03 s, 1.13 s are its programmed schedules, not measured swings; the split into launch, travel and catch is core&apos;s default proportions, not the paper&apos;s). What the physics says of them:</source>
        <translation>Die Fälle der Veröffentlichung mit Ablaufplänen ihrer Länge (Zahlen der Veröffentlichung: 1,53 s, 1,03 s, 1,13 s sind ihre programmierten Ablaufpläne, keine gemessenen Schwünge; die Aufteilung in Start, Weg und Fang sind die Standardanteile von core, nicht die der Veröffentlichung). Was die Physik dazu sagt:</translation>
    </message>
    <message>
        <source>core: the paper&apos;s mu = 874 at every current</source>
        <translation>Kern: mu = 874 der Veröffentlichung bei jedem Strom</translation>
    </message>
    <message>
        <source>core: physical model (demagnetized, saturating rod; nothing fitted)</source>
        <translation>Kern: physikalisches Modell (entmagnetisierter, sättigender Stab; nichts angepasst)</translation>
    </message>
    <message>
        <source>swing: launch to the faces meeting; caught: launch to the catch bond; spare: schedule left after the catch; min launch / min travel: shortest phase that still catches (bisection, 1 ms), the others as scheduled.</source>
        <translation>Schwung: Start bis zum Aufeinandertreffen der Flächen; gefangen: Start bis zur Fangbindung; Rest: verbleibender Plan nach dem Fang; min. Start / min. Weg: kürzeste Phase, die noch fängt (Bisektion, 1 ms), die anderen wie geplant.</translation>
    </message>
    <message>
        <source>%1 of %2 cases caught on the paper&apos;s schedules.</source>
        <translation>%1 von %2 Fällen mit den Ablaufplänen der Veröffentlichung gefangen.</translation>
    </message>
    <message>
        <source>Launching pulse, s (default: the script&apos;s launch phase)</source>
        <translation>Startimpuls, s (Standard: die Startphase des Skripts)</translation>
    </message>
    <message>
        <source>Integration step, s (default 0.0002)</source>
        <translation>Integrationsschritt, s (Standard 0,0002)</translation>
    </message>
    <message>
        <source>Force law: mu (the paper&apos;s mu = 874 at every current, default) or physical (saturating core)</source>
        <translation>Kraftgesetz: mu (mu = 874 der Veröffentlichung bei jedem Strom, Standard) oder physical (sättigender Kern)</translation>
    </message>
    <message>
        <source>--dt &apos;%1&apos; is not a step from 0.000001 to 0.005 s</source>
        <translation>--dt &apos;%1&apos; ist kein Schritt von 0,000001 bis 0,005 s</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu or physical</source>
        <translation>--core &apos;%1&apos; ist weder mu noch physical</translation>
    </message>
    <message>
        <source>%1 has %2 cubes; simulate handles at most %3</source>
        <translation>%1 hat %2 Würfel; simulate verarbeitet höchstens %3</translation>
    </message>
    <message>
        <source>Streams a script&apos;s timed magnet commands to the EVMC transmitter over a serial port (or a pseudo-terminal such as evmc-txemu&apos;s). It waits for the transmitter to answer (a Nano resets when its port opens), uploads the schedule as the transmitter&apos;s queue allows, arms it and, with --trigger, starts it; otherwise the transmitter&apos;s button starts it. Ctrl-C aborts: every magnet off. When the link fails (no answer, damaged or lost bytes) it writes ABORT before closing the port. Exit code 0 when the schedule ran to its end, 3 when the link failed or the run was stopped (aborted, the transmitter&apos;s radio failed, or the transmitter stopped hearing the host).</source>
        <translation>Überträgt die zeitgesteuerten Magnetbefehle eines Skripts über eine serielle Schnittstelle (oder ein Pseudo-Terminal wie das von evmc-txemu) an den EVMC-Sender. Es wartet, bis der Sender antwortet (ein Nano wird beim Öffnen seines Ports zurückgesetzt), lädt den Zeitplan hoch, soweit die Warteschlange des Senders es zulässt, schaltet ihn scharf und startet ihn mit --trigger; andernfalls startet ihn die Taste des Senders. Strg-C bricht ab: alle Magnete aus. Fällt die Verbindung aus (keine Antwort, beschädigte oder verlorene Bytes), wird vor dem Schließen des Ports ABORT geschrieben. Exit-Code 0, wenn der Zeitplan bis zum Ende lief, 3, wenn die Verbindung fehlschlug oder der Lauf gestoppt wurde (abgebrochen, Funkmodul des Senders ausgefallen oder der Sender hörte den Host nicht mehr).</translation>
    </message>
    <message>
        <source>wrote ABORT %1 times before closing the port (unconfirmed; without the host the transmitter stops a run by itself after 1 s)</source>
        <translation>ABORT %1-mal geschrieben, bevor der Port geschlossen wurde (unbestätigt; ohne den Host stoppt der Sender einen Lauf nach 1 s von selbst)</translation>
    </message>
    <message>
        <source>Link: %1 frames sent, %2 sent again (%3 reported damaged by the transmitter, %4 unanswered), %5 acks, %6 naks, %7 damaged answers received, last round trip %8 ms.</source>
        <translation>Verbindung: %1 Frames gesendet, %2 erneut gesendet (%3 vom Sender als beschädigt gemeldet, %4 unbeantwortet), %5 ACKs, %6 NAKs, %7 beschädigte Antworten empfangen, letzte Umlaufzeit %8 ms.</translation>
    </message>
    <message>
        <source>cannot draw the plot &apos;%1&apos;</source>
        <translation>das Diagramm &apos;%1&apos; kann nicht gezeichnet werden</translation>
    </message>
    <message>
        <source>current_A  mu(per-current LSQ)  mu(I) fit  physical core (equivalent mu at %1 mm)</source>
        <translation>current_A     mu(LSQ je Strom)  mu(I)-Fit  physikalischer Kern (äquivalentes mu bei %1 mm)</translation>
    </message>
    <message>
        <source>Writes SYNTHETIC force measurements (not measured: the paper publishes none) for trying &apos;forces calibrate&apos;: the paper&apos;s two experiments, 5 trials each, from the saturating physical core model, with Gaussian noise.</source>
        <translation>Schreibt SYNTHETISCHE Kraftmessungen (nicht gemessen: der Artikel veröffentlicht keine) zum Ausprobieren von &apos;forces calibrate&apos;: die zwei Experimente des Artikels mit je 5 Versuchen, aus dem sättigenden physikalischen Kernmodell, mit gaußschem Rauschen.</translation>
    </message>
    <message>
        <source>Force law: the calibrated mu(I) of a fit.json written by &apos;evmc forces calibrate&apos; (instead of --core)</source>
        <translation>Kraftgesetz: das kalibrierte mu(I) aus einer fit.json von &apos;evmc forces calibrate&apos; (statt --core)</translation>
    </message>
    <message>
        <source>give --core or --fit, not both</source>
        <translation>--core oder --fit angeben, nicht beides</translation>
    </message>
    <message>
        <source>Lower bound: not computed (more than %1 cubes of one type to match)</source>
        <translation>Untere Schranke: nicht berechnet (mehr als %1 Würfel eines Typs zuzuordnen)</translation>
    </message>
    <message>
        <source>Lower bound: %1 maneuvers (each cube matched to a target cell, at least max(Linf, ceil(L1/2)) maneuvers each); the plan has %2 times that</source>
        <translation>Untere Schranke: %1 Manöver (jeder Würfel einer Zielzelle zugeordnet, je mindestens max(Linf, ceil(L1/2)) Manöver); der Plan hat das %2-Fache</translation>
    </message>
    <message>
        <source>Also report how many maneuvers could run in parallel, and a lower bound on the maneuvers</source>
        <translation>Zusätzlich melden, wie viele Manöver parallel laufen könnten, und eine untere Schranke für die Manöver</translation>
    </message>
    <message>
        <source>Electromagnet forces: sweep, calibrate, convergence, phase-sweep, table, synthesize</source>
        <translation>Elektromagnetkräfte: sweep, calibrate, convergence, phase-sweep, table, synthesize</translation>
    </message>
    <message>
        <source>the paper&apos;s Ampere sum against where the second helix starts (0 to 360 degrees)</source>
        <translation>die Ampere-Summe des Artikels in Abhängigkeit vom Anfang der zweiten Helix (0 bis 360 Grad)</translation>
    </message>
    <message>
        <source>The paper&apos;s discretized Ampere sum at one gap as the start of coil 2&apos;s helix turns about its axis from 0 to 360 degrees, against the loop method (the converged reference, which does not depend on it). Both coils at --current, like polarities; force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>Die diskretisierte Ampere-Summe des Artikels bei einem Abstand, während der Anfang der Helix von Spule 2 um ihre Achse von 0 bis 360 Grad gedreht wird, im Vergleich zur Schleifenmethode (der konvergierten Referenz, die davon nicht abhängt). Beide Spulen mit --current, gleiche Polarität; force_N liegt auf der Linie von Spule 1 zu Spule 2: positiv stößt ab.</translation>
    </message>
    <message>
        <source>Gap in mm (default 0.5)</source>
        <translation>Abstand in mm (Standard 0.5)</translation>
    </message>
    <message>
        <source>Ampere elements per turn (default 10, the paper&apos;s)</source>
        <translation>Ampere-Elemente pro Windung (Standard 10, wie im Artikel)</translation>
    </message>
    <message>
        <source>Steps from 0 to 360 degrees (default 36: every 10 degrees)</source>
        <translation>Schritte von 0 bis 360 Grad (Standard 36: alle 10 Grad)</translation>
    </message>
    <message>
        <source>Plot of force against the helix phase (.png or .pdf)</source>
        <translation>Diagramm der Kraft über der Helixphase (.png oder .pdf)</translation>
    </message>
    <message>
        <source>--core physical has no Ampere sum (it always uses the loop method); give mu or air</source>
        <translation>--core physical hat keine Ampere-Summe (es verwendet immer die Schleifenmethode); mu oder air angeben</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not a number of millimetres</source>
        <translation>--gap &apos;%1&apos; ist keine Zahl in Millimetern</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a whole number of 3 to %2 (at most 2 million elements per coil of %3 turns)</source>
        <translation>--per-turn &apos;%1&apos; ist keine ganze Zahl von 3 bis %2 (höchstens 2 Millionen Elemente pro Spule mit %3 Windungen)</translation>
    </message>
    <message>
        <source>--steps &apos;%1&apos; is not a whole number of 2 to 3600</source>
        <translation>--steps &apos;%1&apos; ist keine ganze Zahl von 2 bis 3600</translation>
    </message>
    <message>
        <source>the loop method&apos;s force is 0 at these settings: no percentage to give</source>
        <translation>die Kraft der Schleifenmethode ist bei diesen Einstellungen 0: kein Prozentsatz möglich</translation>
    </message>
    <message>
        <source>%1 per turn (the paper&apos;s)</source>
        <translation>%1 pro Windung (wie im Artikel)</translation>
    </message>
    <message>
        <source>%1 per turn</source>
        <translation>%1 pro Windung</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum, %1 (%2 elements per coil); %3, gap %4 mm, %5 A, core %6</source>
        <translation>Die Ampere-Summe des Artikels, %1 (%2 Elemente pro Spule); %3, Abstand %4 mm, %5 A, Kern %6</translation>
    </message>
    <message>
        <source>Loop method (the converged reference): %1 N</source>
        <translation>Schleifenmethode (die konvergierte Referenz): %1 N</translation>
    </message>
    <message>
        <source>phase_deg    ampere_N   % of loops</source>
        <translation>phase_deg    ampere_N   % von loops</translation>
    </message>
    <message>
        <source>%1 % (at %2 degrees) to %3 % (at %4 degrees) of the loop method&apos;s force</source>
        <translation>%1 % (bei %2 Grad) bis %3 % (bei %4 Grad) der Kraft der Schleifenmethode</translation>
    </message>
    <message>
        <source>Over %1 phases: %2; mean %3 %</source>
        <translation>Über %1 Phasen: %2; Mittel %3 %</translation>
    </message>
    <message>
        <source>%1 Ampere sums in %2 s</source>
        <translation>%1 Ampere-Summen in %2 s</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against where coil 2&apos;s helix starts (%1, gap %2 mm, %3 A, core %4)</source>
        <translation>Die Ampere-Summe des Artikels über dem Anfang der Helix von Spule 2 (%1, Abstand %2 mm, %3 A, Kern %4)</translation>
    </message>
    <message>
        <source>start of coil 2&apos;s helix (degrees)</source>
        <translation>Anfang der Helix von Spule 2 (Grad)</translation>
    </message>
    <message>
        <source>Ampere sum, %1: %2 % to %3 %</source>
        <translation>Ampere-Summe, %1: %2 % bis %3 %</translation>
    </message>
    <message>
        <source>loop method (converged reference, 100 %)</source>
        <translation>Schleifenmethode (konvergierte Referenz, 100 %)</translation>
    </message>
    <message>
        <source>core: the calibrated mu(I) of %1</source>
        <translation>Kern: das kalibrierte mu(I) aus %1</translation>
    </message>
    <message>
        <source>Simulate the paper&apos;s cases on its schedules: swing, catch, time to spare, shortest phases (the paper&apos;s mu and the physical core; with --fit also the calibrated mu(I))</source>
        <translation>Die Fälle der Veröffentlichung mit ihren Ablaufplänen simulieren: Schwung, Fang, verbleibende Zeit, kürzeste Phasen (mu der Veröffentlichung und physikalischer Kern; mit --fit auch das kalibrierte mu(I))</translation>
    </message>
    <message>
        <source>--current-scale %1 drives the magnets at %2 A; %3 is known up to %4 A only (beyond it the force would grow with I^2, as a saturating core does not)</source>
        <translation>--current-scale %1 treibt die Magnete mit %2 A; %3 ist nur bis %4 A bekannt (darüber wüchse die Kraft mit I^2, was ein sättigender Kern nicht tut)</translation>
    </message>
    <message>
        <source>the calibrated mu(I)</source>
        <translation>das kalibrierte mu(I)</translation>
    </message>
    <message>
        <source>the physical core</source>
        <translation>der physikalische Kern</translation>
    </message>
    <message>
        <source>case</source>
        <translation>Fall</translation>
    </message>
    <message>
        <source>schedule s</source>
        <translation>Plan s</translation>
    </message>
    <message>
        <source>swing s</source>
        <translation>Schwung s</translation>
    </message>
    <message>
        <source>caught s</source>
        <translation>gefangen s</translation>
    </message>
    <message>
        <source>spare s</source>
        <translation>Rest s</translation>
    </message>
    <message>
        <source>peak deg/s</source>
        <translation>Spitze Grad/s</translation>
    </message>
    <message>
        <source>impact deg/s</source>
        <translation>Aufprall Grad/s</translation>
    </message>
    <message>
        <source>impact mm/s</source>
        <translation>Aufprall mm/s</translation>
    </message>
    <message>
        <source>min launch s</source>
        <translation>min. Start s</translation>
    </message>
    <message>
        <source>min travel s</source>
        <translation>min. Weg s</translation>
    </message>
    <message>
        <source>result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Of the difference: %1 maneuvers from which cube goes to which cell (the same bound from each cube&apos;s start to where the plan ends it: %2), %3 from the ways (the plan&apos;s maneuvers beyond that bound)</source>
        <translation>Vom Unterschied: %1 Manöver durch die Wahl, welcher Würfel in welche Zelle geht (dieselbe Schranke vom Start jedes Würfels bis dorthin, wo der Plan ihn enden lässt: %2), %3 durch die Wege (die Manöver des Plans über diese Schranke hinaus)</translation>
    </message>
</context>
<context>
    <name>evmc::app::link::Text</name>
    <message>
        <source>message slot %1 ms is outside %2..255 ms</source>
        <translation>Nachrichtenslot %1 ms liegt außerhalb von %2..255 ms</translation>
    </message>
    <message>
        <source>step %1 starts after slot 65535 (%2 s at %3 ms per slot): the schedule is too long</source>
        <translation>Schritt %1 beginnt nach Slot 65535 (%2 s bei %3 ms pro Slot): der Zeitplan ist zu lang</translation>
    </message>
    <message>
        <source>step %1 of the script is illegal; only complete scripts are sent</source>
        <translation>Schritt %1 des Skripts ist unzulässig; nur vollständige Skripte werden gesendet</translation>
    </message>
    <message>
        <source>cube IDs above 511 cannot be addressed by the 16-bit command: %1</source>
        <translation>Würfel-IDs über 511 können mit dem 16-Bit-Befehl nicht adressiert werden: %1</translation>
    </message>
    <message>
        <source>there is no step %1 (the script has %2)</source>
        <translation>es gibt keinen Schritt %1 (das Skript hat %2)</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: DTR cannot be set (%2); carrying on without it</source>
        <translation>%1: DTR kann nicht gesetzt werden (%2); es wird ohne fortgefahren</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>the frame arrived damaged</source>
        <translation>der Frame kam beschädigt an</translation>
    </message>
    <message>
        <source>unknown message type</source>
        <translation>unbekannter Nachrichtentyp</translation>
    </message>
    <message>
        <source>malformed payload</source>
        <translation>fehlerhafte Nutzdaten</translation>
    </message>
    <message>
        <source>not allowed in the transmitter&apos;s present state</source>
        <translation>im aktuellen Zustand des Senders nicht erlaubt</translation>
    </message>
    <message>
        <source>queue full</source>
        <translation>Warteschlange voll</translation>
    </message>
    <message>
        <source>reason %1</source>
        <translation>Grund %1</translation>
    </message>
    <message>
        <source>lost the port: %1</source>
        <translation>Port verloren: %1</translation>
    </message>
    <message>
        <source>opened %1; waiting for the transmitter to answer</source>
        <translation>%1 geöffnet; warte auf Antwort des Senders</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>%1 geschlossen</translation>
    </message>
    <message>
        <source>the link was closed</source>
        <translation>die Verbindung wurde geschlossen</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>cannot write to %1: %2</source>
        <translation>in %1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source> (ahead of the queue)</source>
        <translation> (vor der Warteschlange)</translation>
    </message>
    <message>
        <source>a schedule is already running</source>
        <translation>ein Zeitplan läuft bereits</translation>
    </message>
    <message>
        <source>the transmitter is not connected</source>
        <translation>der Sender ist nicht verbunden</translation>
    </message>
    <message>
        <source>the schedule has no commands</source>
        <translation>der Zeitplan enthält keine Befehle</translation>
    </message>
    <message>
        <source>damaged frame received (error %1), dropped</source>
        <translation>beschädigten Frame empfangen (Fehler %1), verworfen</translation>
    </message>
    <message>
        <source>transmitter answered after %1 ms</source>
        <translation>Sender hat nach %1 ms geantwortet</translation>
    </message>
    <message>
        <source>aborted: every magnet switched off</source>
        <translation>abgebrochen: alle Magnete ausgeschaltet</translation>
    </message>
    <message>
        <source>the transmitter refused %1: %2</source>
        <translation>der Sender hat %1 abgelehnt: %2</translation>
    </message>
    <message>
        <source>schedule completed: %1 commands in %2 slots</source>
        <translation>Zeitplan abgeschlossen: %1 Befehle in %2 Slots</translation>
    </message>
    <message>
        <source>%1 does not take data: %2 bytes waiting for %3 ms</source>
        <translation>%1 nimmt keine Daten an: %2 Bytes warten seit %3 ms</translation>
    </message>
    <message>
        <source>no answer from the transmitter on %1 within %2 s</source>
        <translation>keine Antwort vom Sender an %1 innerhalb von %2 s</translation>
    </message>
    <message>
        <source>the transmitter does not answer (%1 sent %2 times, no reply)</source>
        <translation>der Sender antwortet nicht (%1 %2-mal gesendet, keine Antwort)</translation>
    </message>
    <message>
        <source>%1 went away (unplugged, or its other end closed): %2</source>
        <translation>%1 ist verschwunden (ausgesteckt oder die Gegenseite wurde geschlossen): %2</translation>
    </message>
    <message>
        <source>cannot open %1: permission denied. Add your user to the group &apos;%2&apos; (sudo usermod -aG %2 $USER), then log out and in again</source>
        <translation>%1 kann nicht geöffnet werden: Zugriff verweigert. Fügen Sie Ihren Benutzer der Gruppe „%2“ hinzu (sudo usermod -aG %2 $USER) und melden Sie sich ab und wieder an</translation>
    </message>
    <message>
        <source>cannot open %1: %2 (is it open in another program, such as a serial monitor?)</source>
        <translation>%1 kann nicht geöffnet werden: %2 (ist es in einem anderen Programm geöffnet, etwa einem seriellen Monitor?)</translation>
    </message>
    <message>
        <source>its radio does not confirm its sends (radio fault)</source>
        <translation>sein Funkmodul bestätigt seine Sendungen nicht (Funkfehler)</translation>
    </message>
    <message>
        <source>ABORT seq %1 written %2 times before letting go of the port (not waiting for its answer)</source>
        <translation>ABORT seq %1 %2-mal geschrieben, bevor der Port freigegeben wird (ohne auf die Antwort zu warten)</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: the transmitter got it damaged (try %3)</source>
        <translation>%1 seq %2 erneut gesendet: beim Sender beschädigt angekommen (Versuch %3)</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: no answer (try %3)</source>
        <translation>%1 seq %2 erneut gesendet: keine Antwort (Versuch %3)</translation>
    </message>
    <message>
        <source>the line to the transmitter damages data: %1 was sent %2 times; the transmitter got %3 of the copies damaged, %4 damaged answers came back, and %5 copies had no answer at all (check the cable and the baud rate)</source>
        <translation>die Leitung zum Sender beschädigt Daten: %1 wurde %2-mal gesendet; beim Sender kamen %3 der Kopien beschädigt an, %4 beschädigte Antworten kamen zurück, und %5 Kopien blieben ganz ohne Antwort (Kabel und Baudrate prüfen)</translation>
    </message>
    <message>
        <source>the transmitter&apos;s radio failed (a send was not confirmed) at slot %1: the run was stopped, %2 of %3 commands not sent; the cubes switch off by their watchdog</source>
        <translation>das Funkmodul des Senders ist in Slot %1 ausgefallen (eine Sendung wurde nicht bestätigt): der Lauf wurde gestoppt, %2 von %3 Befehlen nicht gesendet; die Würfel schalten über ihren Watchdog ab</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it was itself stalled for 1 s or more and could not hear the host; %2 of %3 commands not sent</source>
        <translation>der Sender hat den Lauf in Slot %1 gestoppt: er stand selbst 1 s oder länger still und konnte den Host nicht hören; %2 von %3 Befehlen nicht gesendet</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it stopped hearing the host; %2 of %3 commands not sent</source>
        <translation>der Sender hat den Lauf in Slot %1 gestoppt: er hört den Host nicht mehr; %2 von %3 Befehlen nicht gesendet</translation>
    </message>
    <message>
        <source>the run was stopped at the transmitter (slot %1); %2 of %3 commands not sent</source>
        <translation>der Lauf wurde am Sender gestoppt (Slot %1); %2 von %3 Befehlen nicht gesendet</translation>
    </message>
</context>
<context>
    <name>evmc::core</name>
    <message>
        <source>not valid JSON: %1</source>
        <translation>kein gültiges JSON: %1</translation>
    </message>
    <message>
        <source>a project file holds a JSON object</source>
        <translation>eine Projektdatei enthält ein JSON-Objekt</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;evmc-project&quot;</source>
        <translation>&quot;format&quot; muss &quot;evmc-project&quot; sein</translation>
    </message>
    <message>
        <source>unsupported project version (this evmc reads version %1)</source>
        <translation>nicht unterstützte Projektversion (dieses evmc liest Version %1)</translation>
    </message>
    <message>
        <source>unknown field &quot;%1&quot; (expected one of: %2)</source>
        <translation>unbekanntes Feld &quot;%1&quot; (erwartet eines von: %2)</translation>
    </message>
    <message>
        <source>missing the &quot;script&quot; object</source>
        <translation>das Objekt &quot;script&quot; fehlt</translation>
    </message>
    <message>
        <source>missing the &quot;configuration&quot; object</source>
        <translation>das Objekt &quot;configuration&quot; fehlt</translation>
    </message>
    <message>
        <source>next_step must be a whole number in 0..%1</source>
        <translation>next_step muss eine ganze Zahl in 0..%1 sein</translation>
    </message>
    <message>
        <source>cannot open the file</source>
        <translation>die Datei kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>es gibt keinen Würfel %1</translation>
    </message>
    <message>
        <source>the named pivot cube %1 does not exist</source>
        <translation>der angegebene Drehpunktwürfel %1 existiert nicht</translation>
    </message>
    <message>
        <source>cube %1 is not a face neighbour of cube %2 in the plane perpendicular to %3</source>
        <translation>Würfel %1 ist kein Flächennachbar von Würfel %2 in der Ebene senkrecht zu %3</translation>
    </message>
    <message>
        <source>cube %1 has no face neighbour in the plane perpendicular to %2 to pivot on</source>
        <translation>Würfel %1 hat in der Ebene senkrecht zu %2 keinen Flächennachbarn, um den er schwenken kann</translation>
    </message>
    <message>
        <source>the path of cube %1 about cube %2 is obstructed by %3</source>
        <translation>die Bahn von Würfel %1 um Würfel %2 ist durch %3 versperrt</translation>
    </message>
    <message>
        <source>moving cube %1 would split the structure: the other cubes would lose face contact</source>
        <translation>das Bewegen von Würfel %1 würde die Struktur teilen: die anderen Würfel verlören den Flächenkontakt</translation>
    </message>
    <message>
        <source>the start configuration has no cubes</source>
        <translation>die Startkonfiguration enthält keine Würfel</translation>
    </message>
    <message>
        <source>the start has %1 cubes but the target %2 cells</source>
        <translation>der Start hat %1 Würfel, das Ziel aber %2 Zellen</translation>
    </message>
    <message>
        <source>the start configuration is not face-connected</source>
        <translation>die Startkonfiguration ist nicht flächenverbunden</translation>
    </message>
    <message>
        <source>the target lists cell %1 twice</source>
        <translation>das Ziel führt Zelle %1 zweimal auf</translation>
    </message>
    <message>
        <source>the target shape is not face-connected</source>
        <translation>die Zielform ist nicht flächenverbunden</translation>
    </message>
    <message>
        <source>cube type %1: the start has %2 more cubes than the target has cells</source>
        <translation>Würfeltyp %1: der Start hat %2 Würfel mehr, als das Ziel Zellen hat</translation>
    </message>
    <message>
        <source>no legal way on was found with %1 of %2 cubes in place</source>
        <translation>kein zulässiger Weg weiter gefunden, %1 von %2 Würfeln an ihrem Platz</translation>
    </message>
    <message>
        <source>the configuration has no cubes</source>
        <translation>die Konfiguration enthält keine Würfel</translation>
    </message>
    <message>
        <source>cube ID %1 is out of range (1..%2)</source>
        <translation>Würfel-ID %1 liegt außerhalb des Bereichs (1..%2)</translation>
    </message>
    <message>
        <source>cell %1 of cube %2 is out of range (coordinates within +-%3)</source>
        <translation>Zelle %1 von Würfel %2 liegt außerhalb des Bereichs (Koordinaten innerhalb +-%3)</translation>
    </message>
    <message>
        <source>duplicate cube ID %1 (first used at line %2)</source>
        <translation>doppelte Würfel-ID %1 (zuerst verwendet in Zeile %2)</translation>
    </message>
    <message>
        <source>cube %1 is in cell %2, which cube %3 already occupies</source>
        <translation>Würfel %1 ist in Zelle %2, die Würfel %3 bereits belegt</translation>
    </message>
    <message>
        <source>the shape is not face-connected: cubes %1 touch no face of the largest group (%2 cubes)</source>
        <translation>die Form ist nicht flächenverbunden: die Würfel %1 berühren keine Fläche der größten Gruppe (%2 Würfel)</translation>
    </message>
    <message>
        <source>field &quot;%1&quot; is given twice</source>
        <translation>Feld &quot;%1&quot; ist doppelt angegeben</translation>
    </message>
    <message>
        <source>further errors not shown: %1</source>
        <translation>weitere Fehler nicht angezeigt: %1</translation>
    </message>
    <message>
        <source>expected a %1, found a %2</source>
        <translation>%1 erwartet, %2 gefunden</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>ganze Zahl erwartet, %1 gefunden</translation>
    </message>
    <message>
        <source>%1 is out of range (%2..%3)</source>
        <translation>%1 liegt außerhalb des Bereichs (%2..%3)</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>Zahl erwartet, %1 gefunden</translation>
    </message>
    <message>
        <source>unknown format &quot;%1&quot; (expected &quot;evmc-script&quot; or &quot;evmc-shape&quot;)</source>
        <translation>unbekanntes Format &quot;%1&quot; (erwartet &quot;evmc-script&quot; oder &quot;evmc-shape&quot;)</translation>
    </message>
    <message>
        <source>missing field &quot;%1&quot;</source>
        <translation>fehlendes Feld &quot;%1&quot;</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (%2)</source>
        <translation>Formatversion %1 ist neuer als die, die dieses Programm liest (%2)</translation>
    </message>
    <message>
        <source>expected [x, y, z] with three whole numbers</source>
        <translation>[x, y, z] mit drei ganzen Zahlen erwartet</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a rotation of the cube (write the world directions of body X, Y and Z, e.g. &quot;+X+Y+Z&quot; or &quot;+Y-X+Z&quot;)</source>
        <translation>&quot;%1&quot; ist keine Drehung des Würfels (geben Sie die Weltrichtungen der Körperachsen X, Y und Z an, z. B. &quot;+X+Y+Z&quot; oder &quot;+Y-X+Z&quot;)</translation>
    </message>
    <message>
        <source>a shape file holds no maneuvers (use &quot;format&quot;: &quot;evmc-script&quot;)</source>
        <translation>eine Formdatei enthält keine Manöver (verwenden Sie &quot;format&quot;: &quot;evmc-script&quot;)</translation>
    </message>
    <message>
        <source>there is no cube %1 in the configuration</source>
        <translation>in der Konfiguration gibt es keinen Würfel %1</translation>
    </message>
    <message>
        <source>axis &quot;%1&quot; is not X, Y or Z</source>
        <translation>Achse &quot;%1&quot; ist nicht X, Y oder Z</translation>
    </message>
    <message>
        <source>direction &quot;%1&quot; is not CW or CCW</source>
        <translation>Richtung &quot;%1&quot; ist nicht CW oder CCW</translation>
    </message>
    <message>
        <source>unknown CSV header &quot;%1&quot; (expected &quot;index,x,y,z,type&quot; or &quot;x,y,z[,r,g,b,alpha]&quot;)</source>
        <translation>unbekannte CSV-Kopfzeile &quot;%1&quot; (erwartet &quot;index,x,y,z,type&quot; oder &quot;x,y,z[,r,g,b,alpha]&quot;)</translation>
    </message>
    <message>
        <source>expected 5 fields (index,x,y,z,type), found %1</source>
        <translation>5 Felder erwartet (index,x,y,z,type), %1 gefunden</translation>
    </message>
    <message>
        <source>expected 3, 6 or 7 fields (x,y,z[,r,g,b,alpha]), found %1</source>
        <translation>3, 6 oder 7 Felder erwartet (x,y,z[,r,g,b,alpha]), %1 gefunden</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number within +-%2</source>
        <translation>&quot;%1&quot; ist keine ganze Zahl innerhalb +-%2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube index (0..%2)</source>
        <translation>&quot;%1&quot; ist kein Würfelindex (0..%2)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube type (0..1000)</source>
        <translation>&quot;%1&quot; ist kein Würfeltyp (0..1000)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; ist keine Zahl</translation>
    </message>
    <message>
        <source>cube %1 did not reach its destination: it turned at most %2 of %3 degrees</source>
        <translation>Würfel %1 hat sein Ziel nicht erreicht: er drehte sich höchstens um %2 von %3 Grad</translation>
    </message>
    <message>
        <source>cube %1 reached its destination but was not caught: it arrived at %2 deg/s and rebounded</source>
        <translation>Würfel %1 hat sein Ziel erreicht, wurde aber nicht gefangen: er kam mit %2 deg/s an und prallte zurück</translation>
    </message>
    <message>
        <source>the hinge between cubes %1 and %2 opened: the magnets could not hold it</source>
        <translation>das Scharnier zwischen den Würfeln %1 und %2 hat sich geöffnet: die Magnete konnten es nicht halten</translation>
    </message>
    <message>
        <source>cube %1 collided with cube %2</source>
        <translation>Würfel %1 ist mit Würfel %2 kollidiert</translation>
    </message>
    <message>
        <source>no force model is available for the physics preview</source>
        <translation>für die Physikvorschau ist kein Kraftmodell verfügbar</translation>
    </message>
    <message>
        <source>step %1 does not exist: the script has %2 step(s)</source>
        <translation>Schritt %1 existiert nicht: das Skript hat %2 Schritt(e)</translation>
    </message>
    <message>
        <source>step %1 cannot run: step %2 is illegal (%3)</source>
        <translation>Schritt %1 kann nicht ausgeführt werden: Schritt %2 ist unzulässig (%3)</translation>
    </message>
    <message>
        <source>step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <source>step %1 is illegal: %2</source>
        <translation>Schritt %1 ist unzulässig: %2</translation>
    </message>
    <message>
        <source>coil %1 must be positive (got %2 mm)</source>
        <translation>Spulenparameter %1 muss positiv sein (erhalten: %2 mm)</translation>
    </message>
    <message>
        <source>coil turns must be a positive whole number (got %1)</source>
        <translation>die Windungszahl der Spule muss eine positive ganze Zahl sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>coil layers must be a positive whole number (got %1)</source>
        <translation>die Lagenzahl der Spule muss eine positive ganze Zahl sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>coil has more layers (%1) than turns (%2)</source>
        <translation>die Spule hat mehr Lagen (%1) als Windungen (%2)</translation>
    </message>
    <message>
        <source>wire gauge %1 AWG is outside 0..56</source>
        <translation>Drahtstärke %1 AWG liegt außerhalb von 0..56</translation>
    </message>
    <message>
        <source>wire outer diameter %1 mm is smaller than its copper diameter %2 mm</source>
        <translation>der Außendurchmesser des Drahts %1 mm ist kleiner als sein Kupferdurchmesser %2 mm</translation>
    </message>
    <message>
        <source>coil current is not a number</source>
        <translation>der Spulenstrom ist keine Zahl</translation>
    </message>
    <message>
        <source>core initial permeability must be at least 1 (got %1)</source>
        <translation>die Anfangspermeabilität des Kerns muss mindestens 1 sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>core saturation flux density must be positive (got %1 T)</source>
        <translation>die Sättigungsflussdichte des Kerns muss positiv sein (erhalten: %1 T)</translation>
    </message>
    <message>
        <source>effective permeability must be positive (got %1)</source>
        <translation>die effektive Permeabilität muss positiv sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>measured resistance and inductance cannot be negative</source>
        <translation>gemessener Widerstand und gemessene Induktivität dürfen nicht negativ sein</translation>
    </message>
    <message>
        <source>%1 turns per layer at a pitch of %2 mm need %3 mm, more than the winding length %4 mm</source>
        <translation>%1 Windungen pro Lage bei einer Steigung von %2 mm brauchen %3 mm, mehr als die Wicklungslänge %4 mm</translation>
    </message>
    <message>
        <source>the pitch %1 mm is finer than the wire (%2 mm): %3 layer(s) model a winding that needs about %4</source>
        <translation>die Steigung %1 mm ist feiner als der Draht (%2 mm): %3 Lage(n) modellieren eine Wicklung, die etwa %4 braucht</translation>
    </message>
    <message>
        <source>a coil file holds one JSON object</source>
        <translation>eine Spulendatei enthält ein JSON-Objekt</translation>
    </message>
    <message>
        <source>unknown key (see docs/forces.md for the coil file keys)</source>
        <translation>unbekannter Schlüssel (siehe docs/forces.md für die Schlüssel der Spulendatei)</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>ganze Zahl erwartet</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>Zahl erwartet</translation>
    </message>
    <message>
        <source>%1 elements are too few for a coil of %2 layer(s)</source>
        <translation>%1 Elemente sind zu wenig für eine Spule mit %2 Lage(n)</translation>
    </message>
    <message>
        <source>the loop filament needs a whole number (3 or more) of elements per turn: %1 elements for %2 turns</source>
        <translation>das Schleifenfilament braucht eine ganze Zahl (3 oder mehr) von Elementen pro Windung: %1 Elemente für %2 Windungen</translation>
    </message>
    <message>
        <source>unknown arrangement &apos;%1&apos;</source>
        <translation>unbekannte Anordnung &apos;%1&apos;</translation>
    </message>
    <message>
        <source>not an evmc force table (no &apos;# evmc force table 1&apos; line)</source>
        <translation>keine evmc-Krafttabelle (keine Zeile &apos;# evmc force table 1&apos;)</translation>
    </message>
    <message>
        <source>expected the column line gap_m,current_A,fx_N,fy_N,fz_N</source>
        <translation>Spaltenzeile gap_m,current_A,fx_N,fy_N,fz_N erwartet</translation>
    </message>
    <message>
        <source>expected five numbers</source>
        <translation>fünf Zahlen erwartet</translation>
    </message>
    <message>
        <source>the rows do not form a grid of at least 2 gaps, gap-major with ascending currents</source>
        <translation>die Zeilen bilden kein Raster aus mindestens 2 Abständen, nach Abstand geordnet mit aufsteigenden Strömen</translation>
    </message>
    <message>
        <source>coil 1: %1</source>
        <translation>Spule 1: %1</translation>
    </message>
    <message>
        <source>coil 2: %1</source>
        <translation>Spule 2: %1</translation>
    </message>
    <message>
        <source>the gap between the coils must be positive (got %1 mm)</source>
        <translation>der Abstand zwischen den Spulen muss positiv sein (erhalten: %1 mm)</translation>
    </message>
    <message>
        <source>coil %1&apos;s axis and reference must be perpendicular unit vectors</source>
        <translation>Achse und Referenz von Spule %1 müssen senkrechte Einheitsvektoren sein</translation>
    </message>
    <message>
        <source>the coils overlap: their windings interpenetrate by %1 mm</source>
        <translation>die Spulen überlappen: ihre Wicklungen durchdringen sich um %1 mm</translation>
    </message>
    <message>
        <source>the header has no column &apos;%1&apos; (need current_A, gap_mm, force_N, trial)</source>
        <translation>die Kopfzeile hat keine Spalte &apos;%1&apos; (benötigt: current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>%1 fields where the header has %2</source>
        <translation>%1 Felder, wo die Kopfzeile %2 hat</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>a current cannot be negative here (got %1 A)</source>
        <translation>ein Strom darf hier nicht negativ sein (erhalten: %1 A)</translation>
    </message>
    <message>
        <source>the gap must be positive (got %1 mm)</source>
        <translation>der Abstand muss positiv sein (erhalten: %1 mm)</translation>
    </message>
    <message>
        <source>the trial must be a whole number (got %1)</source>
        <translation>der Versuch muss eine ganze Zahl sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>the uncertainty must be a positive number of newtons, at most %2 (got &apos;%1&apos;)</source>
        <translation>die Unsicherheit muss eine positive Zahl von Newton sein, höchstens %2 (erhalten: &apos;%1&apos;)</translation>
    </message>
    <message>
        <source>no header line (current_A, gap_mm, force_N, trial)</source>
        <translation>keine Kopfzeile (current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>no measurement rows</source>
        <translation>keine Messzeilen</translation>
    </message>
    <message>
        <source>the degree of mu(I) must be 0..6 (got %1)</source>
        <translation>der Grad von mu(I) muss 0..6 sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>true oder false erwartet</translation>
    </message>
    <message>
        <source>Launch</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Flug</translation>
    </message>
    <message>
        <source>Catch</source>
        <translation>Fang</translation>
    </message>
    <message>
        <source>caught</source>
        <translation>gefangen</translation>
    </message>
    <message>
        <source>did not reach</source>
        <translation>nicht erreicht</translation>
    </message>
    <message>
        <source>overshot</source>
        <translation>übers Ziel hinaus</translation>
    </message>
    <message>
        <source>hinge opened</source>
        <translation>Scharnier geöffnet</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>Kollision</translation>
    </message>
    <message>
        <source>not simulated</source>
        <translation>nicht simuliert</translation>
    </message>
    <message>
        <source>the planner ran out of memory</source>
        <translation>dem Planer ist der Speicher ausgegangen</translation>
    </message>
    <message>
        <source>placing the target anywhere compares every cube with every target cell: %1 cubes are more than the %2 it takes (place the target yourself)</source>
        <translation>das Ziel beliebig zu platzieren vergleicht jeden Würfel mit jeder Zielzelle: %1 Würfel sind mehr als die %2, die das verkraftet (platzieren Sie das Ziel selbst)</translation>
    </message>
    <message>
        <source>the start and the target span %1 x %2 x %3 cells, and the planner&apos;s grid over that box would have %4 cells, more than its limit of %5 (place the target nearer the start, or anywhere)</source>
        <translation>Start und Ziel umfassen %1 x %2 x %3 Zellen, und das Gitter des Planers über diesem Quader hätte %4 Zellen, mehr als seine Grenze von %5 (platzieren Sie das Ziel näher am Start oder beliebig)</translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation>kein JSON-Objekt: %1</translation>
    </message>
    <message>
        <source>expected a whole number of at least %1</source>
        <translation>erwartet eine ganze Zahl von mindestens %1</translation>
    </message>
    <message>
        <source>says %1 cubes, but initial.csv has %2</source>
        <translation>nennt %1 Würfel, aber initial.csv hat %2</translation>
    </message>
    <message>
        <source>says %1 cube types, but initial.csv has %2</source>
        <translation>nennt %1 Würfeltypen, aber initial.csv hat %2</translation>
    </message>
    <message>
        <source>expected a number from 0 to below 1</source>
        <translation>erwartet eine Zahl von 0 bis unter 1</translation>
    </message>
    <message>
        <source>cannot write the file: no space left on the device (the old file is unchanged)</source>
        <translation>die Datei kann nicht geschrieben werden: kein Platz mehr auf dem Datenträger (die alte Datei ist unverändert)</translation>
    </message>
    <message>
        <source>cannot write the file: the file system is read-only</source>
        <translation>die Datei kann nicht geschrieben werden: das Dateisystem ist schreibgeschützt</translation>
    </message>
    <message>
        <source>cannot write the file: permission denied</source>
        <translation>die Datei kann nicht geschrieben werden: keine Berechtigung</translation>
    </message>
    <message>
        <source>cannot write the file: its folder does not exist</source>
        <translation>die Datei kann nicht geschrieben werden: ihr Ordner existiert nicht</translation>
    </message>
    <message>
        <source>cannot write the file: it is a folder</source>
        <translation>die Datei kann nicht geschrieben werden: es ist ein Ordner</translation>
    </message>
    <message>
        <source>cannot write the file: too large for the file system (the old file is unchanged)</source>
        <translation>die Datei kann nicht geschrieben werden: zu groß für das Dateisystem (die alte Datei ist unverändert)</translation>
    </message>
    <message>
        <source>cannot write the file: %1 (the old file is unchanged)</source>
        <translation>die Datei kann nicht geschrieben werden: %1 (die alte Datei ist unverändert)</translation>
    </message>
    <message>
        <source>a gap, current or force is out of range (gap above 0 up to %1 m, |current| up to %2 A, |force| up to %3 N)</source>
        <translation>ein Abstand, Strom oder eine Kraft liegt außerhalb des Bereichs (Abstand über 0 bis %1 m, |Strom| bis %2 A, |Kraft| bis %3 N)</translation>
    </message>
    <message>
        <source>the axis_offset_m or direction line is out of range (an offset under 1 m, a unit direction)</source>
        <translation>die Zeile axis_offset_m oder direction liegt außerhalb des Bereichs (ein Versatz unter 1 m, eine Einheitsrichtung)</translation>
    </message>
    <message>
        <source>the current %1 A is out of range (0 to %2 A)</source>
        <translation>der Strom %1 A liegt außerhalb des Bereichs (0 bis %2 A)</translation>
    </message>
    <message>
        <source>the gap %1 mm is out of range (above 0, up to %2 mm)</source>
        <translation>der Abstand %1 mm liegt außerhalb des Bereichs (über 0, bis %2 mm)</translation>
    </message>
    <message>
        <source>the force %1 N is out of range (at most %2 N either way)</source>
        <translation>die Kraft %1 N liegt außerhalb des Bereichs (höchstens %2 N in jede Richtung)</translation>
    </message>
    <message>
        <source>launch</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>hinge</source>
        <translation>Scharnier</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>Halten</translation>
    </message>
    <message>
        <source>catch</source>
        <translation>Fang</translation>
    </message>
    <message>
        <source>the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB</source>
        <translation>die Datei hat %1 MiB; evmc liest Skript-, Form- und Projektdateien bis %2 MiB</translation>
    </message>
    <message>
        <source>the air table turns cubes about Z only; cube %1 turns about %2</source>
        <translation>der Lufttisch dreht Würfel nur um Z; Würfel %1 dreht um %2</translation>
    </message>
    <message>
        <source>the air table holds one layer of cubes; cube %1 is at z = %2, cube %3 at z = %4</source>
        <translation>der Lufttisch trägt eine Lage Würfel; Würfel %1 ist bei z = %2, Würfel %3 bei z = %4</translation>
    </message>
    <message>
        <source>the 2-link pendulum model takes two cubes; this lattice has %1</source>
        <translation>das 2-Glieder-Pendelmodell nimmt zwei Würfel; dieses Gitter hat %1</translation>
    </message>
    <message>
        <source>the point-mass pendulum is singular at %1 s (its links come into line); use rigid cubes</source>
        <translation>das Punktmassenpendel ist bei %1 s singulär (seine Glieder liegen in einer Linie); starre Würfel verwenden</translation>
    </message>
    <message>
        <source>a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3</source>
        <translation>ein mu(I) vom Grad %1 braucht mindestens %2 verschiedene Ströme ungleich null; die Daten haben %3</translation>
    </message>
    <message>
        <source>air-table pivot</source>
        <translation>Schwenk auf dem Lufttisch</translation>
    </message>
    <message>
        <source>air-table traversal</source>
        <translation>Traverse auf dem Lufttisch</translation>
    </message>
    <message>
        <source>microgravity pivot</source>
        <translation>Schwenk in Mikrogravitation</translation>
    </message>
    <message>
        <source>microgravity</source>
        <translation>Mikrogravitation</translation>
    </message>
    <message>
        <source>airtable</source>
        <translation>Lufttisch</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>Schwerkraft</translation>
    </message>
    <message>
        <source>pivot</source>
        <translation>Schwenk</translation>
    </message>
    <message>
        <source>traversal</source>
        <translation>Traverse</translation>
    </message>
</context>
</TS>
