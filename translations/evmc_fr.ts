<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>evmc::app::BuiltIn</name>
    <message>
        <source>Four-cube demo</source>
        <translation>Démo à quatre cubes</translation>
    </message>
    <message>
        <source>Four cubes in a row: cube 4 pivots onto cube 3, traverses over cubes 2 and 1, pivots down at the far end; then cube 3 pivots out of the plane about Y.</source>
        <translation>Quatre cubes alignés : le cube 4 pivote sur le cube 3, traverse les cubes 2 et 1, pivote vers le bas à l&apos;autre bout ; puis le cube 3 pivote hors du plan autour de Y.</translation>
    </message>
    <message>
        <source>Pivot primitive</source>
        <translation>Primitive de pivot</translation>
    </message>
    <message>
        <source>The paper&apos;s pivot: cube 2 swings 180 degrees about its shared edge with cube 1 and lands on top of it.</source>
        <translation>Le pivot de l&apos;article : le cube 2 pivote de 180 degrés autour de son arête commune avec le cube 1 et se pose dessus.</translation>
    </message>
    <message>
        <source>Traversal primitive</source>
        <translation>Primitive de traversée</translation>
    </message>
    <message>
        <source>The paper&apos;s traversal: cube 3 turns 90 degrees from the face of cube 1 onto the face of cube 2.</source>
        <translation>La traversée de l&apos;article : le cube 3 tourne de 90 degrés de la face du cube 1 vers la face du cube 2.</translation>
    </message>
    <message>
        <source>chair to table</source>
        <translation>chaise vers table</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 9 maneuvers, reached.</source>
        <translation>Planifié par evmc plan : 9 manœuvres, atteint.</translation>
    </message>
    <message>
        <source>table to couch</source>
        <translation>table vers canapé</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 31 maneuvers, reached.</source>
        <translation>Planifié par evmc plan : 31 manœuvres, atteint.</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>Chaise</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube chair: 3x3 seat at y=1, back at y=2..3 along z=0, four legs at y=0 (y is up).</source>
        <translation>La chaise de 19 cubes de l&apos;article : assise 3x3 à y=1, dossier à y=2..3 le long de z=0, quatre pieds à y=0 (y vers le haut).</translation>
    </message>
    <message>
        <source>Couch</source>
        <translation>Canapé</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube couch: 5x2 seat at y=1, back at y=2 along z=0, four legs at y=0 (y is up).</source>
        <translation>Le canapé de 19 cubes de l&apos;article : assise 5x2 à y=1, dossier à y=2 le long de z=0, quatre pieds à y=0 (y vers le haut).</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Table</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube table: 3x3 top at y=1, two rails at y=0 (z=0 and z=2), four legs at y=-1 (y is up).</source>
        <translation>La table de 19 cubes de l&apos;article : plateau 3x3 à y=1, deux traverses à y=0 (z=0 et z=2), quatre pieds à y=-1 (y vers le haut).</translation>
    </message>
</context>
<context>
    <name>evmc::app::Document</name>
    <message>
        <source>cell %1 is already occupied</source>
        <translation>la cellule %1 est déjà occupée</translation>
    </message>
    <message>
        <source>cell %1 touches no cube face</source>
        <translation>la cellule %1 ne touche aucune face de cube</translation>
    </message>
    <message>
        <source>cell %1 cannot take a cube</source>
        <translation>la cellule %1 ne peut pas recevoir de cube</translation>
    </message>
    <message>
        <source>Add cube %1</source>
        <translation>Ajouter le cube %1</translation>
    </message>
    <message>
        <source>nothing is selected</source>
        <translation>rien n&apos;est sélectionné</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>il n&apos;y a pas de cube %1</translation>
    </message>
    <message>
        <source>removing these cubes would split the structure</source>
        <translation>retirer ces cubes scinderait la structure</translation>
    </message>
    <message>
        <source>Remove cube %1</source>
        <translation>Retirer le cube %1</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cube(s)</source>
        <translation>
            <numerusform>Retirer %n cube</numerusform>
            <numerusform>Retirer %n cubes</numerusform>
        </translation>
    </message>
    <message>
        <source>cell %1 is occupied</source>
        <translation>la cellule %1 est occupée</translation>
    </message>
    <message>
        <source>the moved cubes would not be face-connected to the rest</source>
        <translation>les cubes déplacés ne seraient plus reliés par une face au reste</translation>
    </message>
    <message numerus="yes">
        <source>Move %n cube(s)</source>
        <translation>
            <numerusform>Déplacer %n cube</numerusform>
            <numerusform>Déplacer %n cubes</numerusform>
        </translation>
    </message>
    <message>
        <source>pivot of cube %1</source>
        <translation>pivot du cube %1</translation>
    </message>
    <message>
        <source>traversal of cube %1</source>
        <translation>traversée du cube %1</translation>
    </message>
    <message>
        <source>maneuver of cube %1</source>
        <translation>manœuvre du cube %1</translation>
    </message>
    <message>
        <source>The saved configuration is not the one the script leads to at step %1; the script&apos;s is shown.</source>
        <translation>La configuration enregistrée n&apos;est pas celle à laquelle le script mène à l&apos;étape %1 ; celle du script est affichée.</translation>
    </message>
    <message>
        <source>Append %1</source>
        <translation>Ajouter %1</translation>
    </message>
    <message>
        <source>Insert %1 as step %2</source>
        <translation>Insérer %1 comme étape %2</translation>
    </message>
    <message>
        <source>there is no step %1</source>
        <translation>il n&apos;y a pas d&apos;étape %1</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>aucune étape n&apos;est sélectionnée</translation>
    </message>
    <message>
        <source>Delete step %1</source>
        <translation>Supprimer l&apos;étape %1</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n steps</source>
        <translation>
            <numerusform>Supprimer %n étape</numerusform>
            <numerusform>Supprimer %n étapes</numerusform>
        </translation>
    </message>
    <message>
        <source>Duplicate step %1</source>
        <translation>Dupliquer l&apos;étape %1</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n steps</source>
        <translation>
            <numerusform>Dupliquer %n étape</numerusform>
            <numerusform>Dupliquer %n étapes</numerusform>
        </translation>
    </message>
    <message>
        <source>steps move one place at a time</source>
        <translation>les étapes se déplacent d&apos;une place à la fois</translation>
    </message>
    <message>
        <source>step %1 is already the first</source>
        <translation>l&apos;étape %1 est déjà la première</translation>
    </message>
    <message>
        <source>step %1 is already the last</source>
        <translation>l&apos;étape %1 est déjà la dernière</translation>
    </message>
    <message>
        <source>Move step %1 up</source>
        <translation>Monter l&apos;étape %1</translation>
    </message>
    <message>
        <source>Move step %1 down</source>
        <translation>Descendre l&apos;étape %1</translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps up</source>
        <translation>
            <numerusform>Monter %n étape</numerusform>
            <numerusform>Monter %n étapes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps down</source>
        <translation>
            <numerusform>Descendre %n étape</numerusform>
            <numerusform>Descendre %n étapes</numerusform>
        </translation>
    </message>
    <message>
        <source>step %1 is already there</source>
        <translation>l&apos;étape %1 y est déjà</translation>
    </message>
    <message>
        <source>Move step %1 to %2</source>
        <translation>Déplacer l&apos;étape %1 en %2</translation>
    </message>
    <message>
        <source>the new order does not hold every step once</source>
        <translation>le nouvel ordre ne contient pas chaque étape une fois</translation>
    </message>
    <message>
        <source>nothing changed</source>
        <translation>rien n&apos;a changé</translation>
    </message>
    <message numerus="yes">
        <source>Reorder %n steps</source>
        <translation>
            <numerusform>Réordonner %n étape</numerusform>
            <numerusform>Réordonner %n étapes</numerusform>
        </translation>
    </message>
    <message>
        <source>a wait lasts 0 to 3600 s</source>
        <translation>une attente dure de 0 à 3600 s</translation>
    </message>
    <message>
        <source>a phase lasts 0 to 60 s</source>
        <translation>une phase dure de 0 à 60 s</translation>
    </message>
    <message>
        <source>the PWM duty is 0 to 255</source>
        <translation>le rapport cyclique PWM va de 0 à 255</translation>
    </message>
    <message>
        <source>Edit step %1</source>
        <translation>Modifier l&apos;étape %1</translation>
    </message>
    <message>
        <source>a wait goes before a step: select one</source>
        <translation>une attente se place avant une étape : sélectionnez-en une</translation>
    </message>
    <message>
        <source>a wait must last longer than 0 s</source>
        <translation>une attente doit durer plus de 0 s</translation>
    </message>
    <message>
        <source>Wait %1 s before step %2</source>
        <translation>Attendre %1 s avant l&apos;étape %2</translation>
    </message>
    <message>
        <source>the start configuration is edited before step 1 only (the view shows the configuration before step %1): go to the start, or make this configuration the new start (Script menu)</source>
        <translation>la configuration de départ ne se modifie qu&apos;avant l&apos;étape 1 (la vue montre la configuration avant l&apos;étape %1) : revenez au départ, ou faites de cette configuration le nouveau départ (menu Script)</translation>
    </message>
    <message>
        <source>the last cube stays</source>
        <translation>le dernier cube reste</translation>
    </message>
    <message>
        <source>the configuration shown is already the start</source>
        <translation>la configuration affichée est déjà le départ</translation>
    </message>
    <message>
        <source>Make the configuration before step %1 the start</source>
        <translation>Faire de la configuration avant l&apos;étape %1 le départ</translation>
    </message>
</context>
<context>
    <name>evmc::app::ForcesDock</name>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>moyenne mesurée +- 1 écart-type</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>mesuré (brut)</translation>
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
        <translation>Degré du polynôme mu(I) = c0 + c1 I + ...</translation>
    </message>
    <message>
        <source>Load measured CSV...</source>
        <translation>Charger des mesures CSV...</translation>
    </message>
    <message>
        <source>Calibrate mu(I)</source>
        <translation>Calibrer mu(I)</translation>
    </message>
    <message>
        <source>Least-squares fit of mu(I) to the loaded measurements</source>
        <translation>Ajustement par moindres carrés de mu(I) aux mesures chargées</translation>
    </message>
    <message>
        <source>Export plot...</source>
        <translation>Exporter le graphique...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>Exporter en CSV...</translation>
    </message>
    <message>
        <source>gap between windings (mm)</source>
        <translation>écart entre les enroulements (mm)</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>courant (A)</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>force (mN)</translation>
    </message>
    <message>
        <source>Current (force vs gap)</source>
        <translation>Courant (force en fonction de l&apos;écart)</translation>
    </message>
    <message>
        <source>Gap (force vs current)</source>
        <translation>Écart (force en fonction du courant)</translation>
    </message>
    <message>
        <source>mu(I) degree</source>
        <translation>Degré de mu(I)</translation>
    </message>
    <message>
        <source>%1: no measurements</source>
        <translation>%1 : aucune mesure</translation>
    </message>
    <message>
        <source>%1, line %2: gap %3 mm cannot be computed</source>
        <translation>%1, ligne %2 : l&apos;écart de %3 mm ne peut pas être calculé</translation>
    </message>
    <message>
        <source>Load measurements first</source>
        <translation>Chargez d&apos;abord des mesures</translation>
    </message>
    <message>
        <source>predicted, fitted mu(I)</source>
        <translation>prédit, mu(I) ajusté</translation>
    </message>
    <message>
        <source>predicted, mu = %1</source>
        <translation>prédit, mu = %1</translation>
    </message>
    <message>
        <source>%1: the file must end in .png or .pdf</source>
        <translation>%1 : le fichier doit se terminer par .png ou .pdf</translation>
    </message>
    <message>
        <source>Load measured forces</source>
        <translation>Charger les forces mesurées</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Fichiers CSV (*.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 chargé</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exporter le graphique</translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 écrit</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>Exporter en CSV</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Échec de l&apos;exportation</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s)</source>
        <translation>
            <numerusform>%1 : %n ligne</numerusform>
            <numerusform>%1 : %n lignes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s). Fitted mu(%2 A) = %3; rms residual %4 mN; R^2 = %5</source>
        <translation>
            <numerusform>%1 : %n ligne. mu(%2 A) ajusté = %3 ; résidu RMS %4 mN ; R^2 = %5</numerusform>
            <numerusform>%1 : %n lignes. mu(%2 A) ajusté = %3 ; résidu RMS %4 mN ; R^2 = %5</numerusform>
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
        <translation>Un port série de la liste, ou tout chemin tel que /dev/pts/5</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualiser</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Port :</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>Bauds :</translation>
    </message>
    <message>
        <source>Raise DTR (resets a Nano on open)</source>
        <translation>Activer DTR (réinitialise un Nano à l&apos;ouverture)</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>État :</translation>
    </message>
    <message>
        <source>Health:</source>
        <translation>Qualité :</translation>
    </message>
    <message>
        <source>Schedule</source>
        <translation>Séquence</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Message slot:</source>
        <translation>Créneau de message :</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>Script entier</translation>
    </message>
    <message>
        <source>Send:</source>
        <translation>Envoyer :</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Armer</translation>
    </message>
    <message>
        <source>Upload and arm; the transmitter&apos;s button starts it</source>
        <translation>Téléverser et armer ; le bouton de l&apos;émetteur la lance</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Déclencher</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Interrompre</translation>
    </message>
    <message>
        <source>Every magnet off at once, ahead of the queue, then stop</source>
        <translation>Tous les aimants éteints immédiatement, avant la file d&apos;attente, puis arrêt</translation>
    </message>
    <message>
        <source>Power down all</source>
        <translation>Tout éteindre</translation>
    </message>
    <message>
        <source>Progress:</source>
        <translation>Progression :</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <source>Save log...</source>
        <translation>Enregistrer le journal...</translation>
    </message>
    <message>
        <source>Save the link log</source>
        <translation>Enregistrer le journal de liaison</translation>
    </message>
    <message>
        <source>Logs (*.log *.txt)</source>
        <translation>Journaux (*.log *.txt)</translation>
    </message>
    <message>
        <source>Type or pick a port first.</source>
        <translation>Saisissez ou choisissez d&apos;abord un port.</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>non connecté</translation>
    </message>
    <message>
        <source>waiting for the transmitter...</source>
        <translation>en attente de l&apos;émetteur...</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>connecté</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>transmission en cours</translation>
    </message>
    <message>
        <source>failed (connect again)</source>
        <translation>échec (reconnecter)</translation>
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
        <translation>Étape courante</translation>
    </message>
    <message>
        <source>Selected steps</source>
        <translation>Étapes sélectionnées</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Échec de l&apos;enregistrement</translation>
    </message>
    <message>
        <source>The script has no steps: record some in the viewport.</source>
        <translation>Le script n&apos;a pas d&apos;étapes : enregistrez-en dans la vue.</translation>
    </message>
    <message>
        <source>No step is selected.</source>
        <translation>Aucune étape n&apos;est sélectionnée.</translation>
    </message>
    <message>
        <source>Every step has run: go back to send one.</source>
        <translation>Toutes les étapes ont été exécutées : revenez en arrière pour en envoyer une.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: nothing can be sent from there.</source>
        <translation>L&apos;étape %1 est illégale : rien ne peut être envoyé à partir de là.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: the run stops before it.</source>
        <translation>L&apos;étape %1 est illégale : l&apos;exécution s&apos;arrête avant elle.</translation>
    </message>
    <message>
        <source>Step %1: cube %2 is beyond the 16-bit command word (IDs 1 to %3)</source>
        <translation>Étape %1 : le cube %2 dépasse le mot de commande de 16 bits (ID 1 à %3)</translation>
    </message>
    <message>
        <source>release</source>
        <translation>relâchement</translation>
    </message>
    <message>
        <source>Step %1: cube %2 magnet %3 is switched on at PWM duty 0: the cube leaves it off</source>
        <translation>Étape %1 : l&apos;aimant %3 du cube %2 est activé avec un rapport cyclique PWM de 0 : le cube le laisse éteint</translation>
    </message>
    <message>
        <source>Step %1: PWM duty %2 is outside the transmitter&apos;s 0 to 255; it is sent as %3</source>
        <translation>Étape %1 : le rapport cyclique %2 sort des 0 à 255 de l&apos;émetteur ; il est envoyé comme %3</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>attente</translation>
    </message>
    <message>
        <source>step %1 of %2, %3</source>
        <translation>étape %1 sur %2, %3</translation>
    </message>
    <message>
        <source>steps %1 to %2 done</source>
        <translation>étapes %1 à %2 terminées</translation>
    </message>
    <message>
        <source>stopped at %1</source>
        <translation>arrêté à %1</translation>
    </message>
    <message>
        <source>Cannot save the log: %1</source>
        <translation>Impossible d&apos;enregistrer le journal : %1</translation>
    </message>
    <message>
        <source>Raise DTR</source>
        <translation>Activer DTR</translation>
    </message>
    <message numerus="yes">
        <source>Step %1, %2: slot %3 has %4 commands; one radio message carries %5, so %n spill(s) into the next slot (%6 ms late)</source>
        <translation>
            <numerusform>Étape %1, %2 : le créneau %3 a %4 commandes ; un message radio en porte %5, donc %n passe au créneau suivant (%6 ms de retard)</numerusform>
            <numerusform>Étape %1, %2 : le créneau %3 a %4 commandes ; un message radio en porte %5, donc %n passent au créneau suivant (%6 ms de retard)</numerusform>
        </translation>
    </message>
    <message>
        <source>round trip %1; acknowledged %2, refused %3, sent again %4, errors %5</source>
        <translation>aller-retour %1 ; acquittés %2, refusés %3, renvoyés %4, erreurs %5</translation>
    </message>
    <message numerus="yes">
        <source>Steps %1 to %2: %Ln command(s) in %3 slots of %4 ms (%5 s)</source>
        <translation>
            <numerusform>Étapes %1 à %2 : %Ln commande en %3 créneaux de %4 ms (%5 s)</numerusform>
            <numerusform>Étapes %1 à %2 : %Ln commandes en %3 créneaux de %4 ms (%5 s)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::MainWindow</name>
    <message>
        <source>EVMC projects (*.evmc);;Scripts and shapes (*.json *.csv);;All files (*)</source>
        <translation>Projets EVMC (*.evmc);;Scripts et formes (*.json *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Maneuvers</source>
        <translation>Manœuvres</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Liaison</translation>
    </message>
    <message>
        <source>The new language applies from the next start.</source>
        <translation>La nouvelle langue s&apos;applique au prochain démarrage.</translation>
    </message>
    <message>
        <source>Ready. Open a project or pick a built-in script in the Maneuvers dock.</source>
        <translation>Prêt. Ouvrez un projet ou choisissez un script intégré dans le panneau Manœuvres.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nouveau</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Ouvrir...</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Save &amp;As...</source>
        <translation>Enregistrer &amp;sous...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Maneuver Mode (select, then click an arrow)</source>
        <translation>Mode &amp;manœuvre (sélectionner, puis cliquer une flèche)</translation>
    </message>
    <message>
        <source>&amp;Add Cubes (click a face)</source>
        <translation>&amp;Ajouter des cubes (cliquer une face)</translation>
    </message>
    <message>
        <source>Remo&amp;ve Cubes (click a cube)</source>
        <translation>Reti&amp;rer des cubes (cliquer un cube)</translation>
    </message>
    <message>
        <source>&amp;Delete Selection</source>
        <translation>&amp;Supprimer la sélection</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>&amp;Désélectionner tout</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Fit to View</source>
        <translation>A&amp;juster à la vue</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Panneaux</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>&amp;About EVMC</source>
        <translation>À &amp;propos d&apos;EVMC</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>À propos de &amp;Qt</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>%1[*] - EVMC</source>
        <translation>%1[*] - EVMC</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>Le projet contient des modifications non enregistrées. Les enregistrer d&apos;abord ?</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Ouvrir</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>Impossible d&apos;ouvrir %1</translation>
    </message>
    <message>
        <source>Save As</source>
        <translation>Enregistrer sous</translation>
    </message>
    <message>
        <source>EVMC projects (*.evmc)</source>
        <translation>Projets EVMC (*.evmc)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Échec de l&apos;enregistrement</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>About EVMC</source>
        <translation>À propos d&apos;EVMC</translation>
    </message>
    <message>
        <source>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control: design lattices of ElectroVoxel cubes, script their pivots and traversals, see every electromagnet each phase switches, and stream the commands to the cubes.&lt;/p&gt;&lt;p&gt;After Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control : concevoir des réseaux de cubes ElectroVoxel, scripter leurs pivots et traversées, voir chaque électroaimant commuté à chaque phase, et envoyer les commandes aux cubes.&lt;/p&gt;&lt;p&gt;D&apos;après Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>Aperçu</translation>
    </message>
    <message>
        <source>Forces</source>
        <translation>Forces</translation>
    </message>
    <message>
        <source>&amp;Plan to Target...</source>
        <translation>&amp;Planifier vers une cible...</translation>
    </message>
    <message numerus="yes">
        <source>Planned %n maneuver(s)</source>
        <translation>
            <numerusform>%n manœuvre planifiée</numerusform>
            <numerusform>%n manœuvres planifiées</numerusform>
        </translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>Restart EVMC now in the new language?</source>
        <translation>Redémarrer EVMC maintenant dans la nouvelle langue ?</translation>
    </message>
    <message>
        <source>The run is complete.</source>
        <translation>L&apos;exécution est terminée.</translation>
    </message>
    <message>
        <source>The run stopped at step %1; every magnet is off.</source>
        <translation>L&apos;exécution s&apos;est arrêtée à l&apos;étape %1 ; tous les aimants sont éteints.</translation>
    </message>
    <message>
        <source>Edit the start</source>
        <translation>Modifier le départ</translation>
    </message>
    <message>
        <source>Cubes are added, removed and moved in the start configuration, before step 1; the view shows the configuration before step %1.

Make this configuration the new start? The steps before it leave the script (Undo brings them back).</source>
        <translation>Les cubes s&apos;ajoutent, se retirent et se déplacent dans la configuration de départ, avant l&apos;étape 1 ; la vue montre la configuration avant l&apos;étape %1.

Faire de cette configuration le nouveau départ ? Les étapes qui la précèdent quittent le script (Annuler les rétablit).</translation>
    </message>
    <message numerus="yes">
        <source>Plan of %n maneuver(s)</source>
        <translation>
            <numerusform>Plan de %n manœuvre</numerusform>
            <numerusform>Plan de %n manœuvres</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Script</source>
        <translation>&amp;Script</translation>
    </message>
    <message>
        <source>Make This Configuration the &amp;Start</source>
        <translation>Faire de cette configuration le &amp;départ</translation>
    </message>
    <message>
        <source>The configuration shown is the new start.</source>
        <translation>La configuration affichée est le nouveau départ.</translation>
    </message>
    <message>
        <source>&amp;Export Script...</source>
        <translation>&amp;Exporter le script...</translation>
    </message>
    <message>
        <source>Export Script</source>
        <translation>Exporter le script</translation>
    </message>
    <message>
        <source>Scripts (*.json)</source>
        <translation>Scripts (*.json)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Échec de l&apos;exportation</translation>
    </message>
    <message>
        <source>(step %1 is illegal: run-script stops there)</source>
        <translation>(l&apos;étape %1 est illégale : run-script s&apos;y arrête)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %Ln cube(s)</source>
        <translation>
            <numerusform>%1 ouvert : %Ln cube</numerusform>
            <numerusform>%1 ouvert : %Ln cubes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::ManeuverDock</name>
    <message>
        <source>Release</source>
        <translation>Relâchement</translation>
    </message>
    <message>
        <source>Built-in scripts and shapes</source>
        <translation>Scripts et formes intégrés</translation>
    </message>
    <message>
        <source>Open script...</source>
        <translation>Ouvrir un script...</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Lecture</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop after the current maneuver</source>
        <translation>S&apos;arrêter après la manœuvre en cours</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêt</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>Arrêter maintenant</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>instantané</translation>
    </message>
    <message>
        <source>Animation speed: 1 x is real time, 0 skips the animation</source>
        <translation>Vitesse d&apos;animation : 1 x est le temps réel, 0 saute l&apos;animation</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Vitesse :</translation>
    </message>
    <message>
        <source>Phase / cube</source>
        <translation>Phase / cube</translation>
    </message>
    <message>
        <source>Magnet</source>
        <translation>Aimant</translation>
    </message>
    <message>
        <source>Polarity</source>
        <translation>Polarité</translation>
    </message>
    <message>
        <source>Duty</source>
        <translation>Rapport cyclique</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>sur le cube %1</translation>
    </message>
    <message>
        <source>Step %1: %2 of cube %3 on cube %4, %5 s</source>
        <translation>Étape %1 : %2 du cube %3 sur le cube %4, %5 s</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>cube %1</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 s)</translation>
    </message>
    <message>
        <source>The script has run to its end.</source>
        <translation>Le script est arrivé à sa fin.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>script&apos;s</source>
        <translation>du script</translation>
    </message>
    <message>
        <source>Run the current step</source>
        <translation>Exécuter l&apos;étape courante</translation>
    </message>
    <message>
        <source>Run the steps one after another</source>
        <translation>Exécuter les étapes l&apos;une après l&apos;autre</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Départ</translation>
    </message>
    <message>
        <source>Back to the start configuration (step 1)</source>
        <translation>Retour à la configuration de départ (étape 1)</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>On: a click on a green arrow adds the maneuver after the current step. Off: it only previews it</source>
        <translation>Activé : un clic sur une flèche verte ajoute la manœuvre après l&apos;étape courante. Désactivé : simple aperçu</translation>
    </message>
    <message>
        <source>&amp;Delete Steps</source>
        <translation>&amp;Supprimer les étapes</translation>
    </message>
    <message>
        <source>Delete the selected steps</source>
        <translation>Supprimer les étapes sélectionnées</translation>
    </message>
    <message>
        <source>D&amp;uplicate Steps</source>
        <translation>D&amp;upliquer les étapes</translation>
    </message>
    <message>
        <source>Copy the selected steps after the last of them</source>
        <translation>Copier les étapes sélectionnées après la dernière d&apos;entre elles</translation>
    </message>
    <message>
        <source>Move Steps &amp;Up</source>
        <translation>&amp;Monter les étapes</translation>
    </message>
    <message>
        <source>Move the selected steps one place earlier</source>
        <translation>Avancer les étapes sélectionnées d&apos;une place</translation>
    </message>
    <message>
        <source>Move Steps Do&amp;wn</source>
        <translation>&amp;Descendre les étapes</translation>
    </message>
    <message>
        <source>Move the selected steps one place later</source>
        <translation>Reculer les étapes sélectionnées d&apos;une place</translation>
    </message>
    <message>
        <source>Insert &amp;Wait</source>
        <translation>Insérer une &amp;attente</translation>
    </message>
    <message>
        <source>Wait 0.5 s more before the selected step</source>
        <translation>Attendre 0,5 s de plus avant l&apos;étape sélectionnée</translation>
    </message>
    <message>
        <source>&amp;Go to Step</source>
        <translation>&amp;Aller à l&apos;étape</translation>
    </message>
    <message>
        <source>Show the configuration before the selected step</source>
        <translation>Afficher la configuration avant l&apos;étape sélectionnée</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>aucune étape n&apos;est sélectionnée</translation>
    </message>
    <message>
        <source>Steps:</source>
        <translation>Étapes :</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Dupliquer</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Monter</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Descendre</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>Attente</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Aller à</translation>
    </message>
    <message>
        <source>Selected step</source>
        <translation>Étape sélectionnée</translation>
    </message>
    <message>
        <source>Wait before:</source>
        <translation>Attente avant :</translation>
    </message>
    <message>
        <source>Launch:</source>
        <translation>Lancement :</translation>
    </message>
    <message>
        <source>Travel:</source>
        <translation>Trajet :</translation>
    </message>
    <message>
        <source>Catch:</source>
        <translation>Capture :</translation>
    </message>
    <message>
        <source>PWM duty of every magnet of this maneuver, 0..255</source>
        <translation>Rapport cyclique PWM de chaque aimant de cette manœuvre, 0..255</translation>
    </message>
    <message>
        <source>PWM duty:</source>
        <translation>Rapport cyclique PWM :</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Appliquer</translation>
    </message>
    <message>
        <source>%1. %2 about %3 %4</source>
        <translation>%1. %2 autour de %3 %4</translation>
    </message>
    <message>
        <source>(wait %1 s)</source>
        <translation>(attente %1 s)</translation>
    </message>
    <message>
        <source>[own timing]</source>
        <translation>[durées propres]</translation>
    </message>
    <message>
        <source>%1  -- step %2 illegal: %3</source>
        <translation>%1  -- étape %2 illégale : %3</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>Étape %1</translation>
    </message>
    <message>
        <source>The script has no maneuvers: with Record on, click a green arrow.</source>
        <translation>Le script n&apos;a pas de manœuvres : avec Enregistrer activé, cliquez sur une flèche verte.</translation>
    </message>
    <message>
        <source>Every step has run.</source>
        <translation>Toutes les étapes ont été exécutées.</translation>
    </message>
    <message>
        <source>Step %1 is illegal: %2</source>
        <translation>L&apos;étape %1 est illégale : %2</translation>
    </message>
    <message>
        <source>Stopped before step %1, which is illegal: %2</source>
        <translation>Arrêt avant l&apos;étape %1, qui est illégale : %2</translation>
    </message>
    <message>
        <source>Ste&amp;p</source>
        <translation>&amp;Pas</translation>
    </message>
    <message>
        <source>P&amp;lay</source>
        <translation>&amp;Lire</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;Arrêter</translation>
    </message>
    <message>
        <source>Back to the S&amp;tart</source>
        <translation>Retour au dépar&amp;t</translation>
    </message>
</context>
<context>
    <name>evmc::app::PlanDialog</name>
    <message>
        <source>Plan to target</source>
        <translation>Planifier vers une cible</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>Intégré : %1</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>Fichier...</translation>
    </message>
    <message>
        <source>Target shape:</source>
        <translation>Forme cible :</translation>
    </message>
    <message>
        <source>Place the target anywhere (best translation)</source>
        <translation>Placer la cible n&apos;importe où (meilleure translation)</translation>
    </message>
    <message>
        <source>Cube types must match</source>
        <translation>Les types de cube doivent correspondre</translation>
    </message>
    <message>
        <source>no cap</source>
        <translation>sans limite</translation>
    </message>
    <message>
        <source> maneuvers</source>
        <translation> manœuvres</translation>
    </message>
    <message>
        <source>Move cap:</source>
        <translation>Limite de manœuvres :</translation>
    </message>
    <message numerus="yes">
        <source>Start: %n cube(s).</source>
        <translation>
            <numerusform>Départ : %n cube.</numerusform>
            <numerusform>Départ : %n cubes.</numerusform>
        </translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planifier</translation>
    </message>
    <message>
        <source>Load as script</source>
        <translation>Charger comme script</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>Annulation...</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>Forme cible</translation>
    </message>
    <message>
        <source>Shapes and scripts (*.json *.csv);;All files (*)</source>
        <translation>Formes et scripts (*.json *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message numerus="yes">
        <source>Target: %1, %n cube(s).</source>
        <translation>
            <numerusform>Cible : %1, %n cube.</numerusform>
            <numerusform>Cible : %1, %n cubes.</numerusform>
        </translation>
    </message>
    <message>
        <source>Planning...</source>
        <translation>Planification...</translation>
    </message>
    <message>
        <source>Plan to %1</source>
        <translation>Plan vers %1</translation>
    </message>
    <message>
        <source>Planned by EVMC: %1 maneuvers (%2 pivots, %3 traversals), %4 of %5 cubes on the target.</source>
        <translation>Planifié par EVMC : %1 manœuvres (%2 pivots, %3 traversées), %4 cubes sur %5 sur la cible.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Processor time for the whole planning: building a complete plan, then shortening it</source>
        <translation>Temps processeur pour toute la planification : construire un plan complet, puis le raccourcir</translation>
    </message>
    <message>
        <source>Time budget:</source>
        <translation>Budget de temps :</translation>
    </message>
    <message numerus="yes">
        <source>The target has %n cube(s), the configuration %1: they must be equal.</source>
        <translation>
            <numerusform>La cible a %n cube, la configuration %1 : ils doivent être égaux.</numerusform>
            <numerusform>La cible a %n cubes, la configuration %1 : ils doivent être égaux.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 2 of 2, shortening: the best complete plan has %n maneuver(s); %1 of %2 s of processor time used (Cancel keeps the best plan).</source>
        <translation>
            <numerusform>Phase 2 sur 2, raccourcissement : le meilleur plan complet a %n manœuvre ; %1 s sur %2 s de temps processeur utilisées (Annuler garde le meilleur plan).</numerusform>
            <numerusform>Phase 2 sur 2, raccourcissement : le meilleur plan complet a %n manœuvres ; %1 s sur %2 s de temps processeur utilisées (Annuler garde le meilleur plan).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n cube(s) on the target</source>
        <translation>
            <numerusform>%1 sur %n cube sur la cible</numerusform>
            <numerusform>%1 sur %n cubes sur la cible</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The move cap stopped the plan after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Le plafond de manœuvres a arrêté le plan après %n manœuvre : %1.</numerusform>
            <numerusform>Le plafond de manœuvres a arrêté le plan après %n manœuvres : %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>No legal way on after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Aucune suite légale après %n manœuvre : %1.</numerusform>
            <numerusform>Aucune suite légale après %n manœuvres : %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>Annulé après %n manœuvre : %1.</numerusform>
            <numerusform>Annulé après %n manœuvres : %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 1 of 2, building a complete plan: %1 of %n cube(s) placed; maneuvers so far: %2.</source>
        <translation>
            <numerusform>Phase 1 sur 2, construction d&apos;un plan complet : %1 sur %n cube placé ; manœuvres jusqu&apos;ici : %2.</numerusform>
            <numerusform>Phase 1 sur 2, construction d&apos;un plan complet : %1 sur %n cubes placés ; manœuvres jusqu&apos;ici : %2.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reached the target in %n maneuver(s) (pivots: %1, traversals: %2); %3 s of processor time, %4 s in all.</source>
        <translation>
            <numerusform>Cible atteinte en %n manœuvre (pivots : %1, traversées : %2) ; %3 s de temps processeur, %4 s au total.</numerusform>
            <numerusform>Cible atteinte en %n manœuvres (pivots : %1, traversées : %2) ; %3 s de temps processeur, %4 s au total.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::PreviewDock</name>
    <message>
        <source>time (s)</source>
        <translation>temps (s)</translation>
    </message>
    <message>
        <source>Microgravity</source>
        <translation>Microgravité</translation>
    </message>
    <message>
        <source>Air table</source>
        <translation>Table à air</translation>
    </message>
    <message>
        <source>Gravity on a table</source>
        <translation>Gravité sur une table</translation>
    </message>
    <message>
        <source>Current maneuver</source>
        <translation>Manœuvre en cours</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>Script entier</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Temps réel</translation>
    </message>
    <message>
        <source>%1x slow motion</source>
        <translation>ralenti %1x</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Exécuter</translation>
    </message>
    <message>
        <source>Simulate with ODE: magnet forces from the force model, switched by the phase schedule</source>
        <translation>Simuler avec ODE : forces magnétiques issues du modèle de force, commutées selon la séquence des phases</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Lecture</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>Pas encore exécuté.</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>angle de charnière (degrés)</translation>
    </message>
    <message>
        <source>force (N): &gt; 0 repels</source>
        <translation>force (N) : &gt; 0 répulsive</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Environnement</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simuler</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <source>Simulating...</source>
        <translation>Simulation...</translation>
    </message>
    <message>
        <source>Step %1, cube %2: %3</source>
        <translation>Étape %1, cube %2 : %3</translation>
    </message>
    <message>
        <source>hinge angle</source>
        <translation>angle de charnière</translation>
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
        <translation>Étape</translation>
    </message>
    <message>
        <source>Cube</source>
        <translation>Cube</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Swing (s)</source>
        <translation>Rotation (s)</translation>
    </message>
    <message>
        <source>Caught (s)</source>
        <translation>Capté (s)</translation>
    </message>
    <message>
        <source>Caught: %1 of %2.</source>
        <translation>Captés : %1 sur %2.</translation>
    </message>
    <message>
        <source>Force law</source>
        <translation>Loi de force</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874</source>
        <translation>mu = 874 de l&apos;article</translation>
    </message>
    <message>
        <source>Physical core</source>
        <translation>Noyau physique</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874 holds at every current (the force grows with I^2); the physical core saturates, with nothing fitted (its force table takes a few seconds on the first run); a calibrated mu(I) comes from the Forces dock</source>
        <translation>Le mu = 874 de l&apos;article vaut à tout courant (la force croît comme I^2) ; le noyau physique sature, sans rien d&apos;ajusté (sa table de forces prend quelques secondes au premier calcul) ; un mu(I) étalonné vient du panneau Forces</translation>
    </message>
    <message>
        <source>Calibrated mu(I)</source>
        <translation>mu(I) étalonné</translation>
    </message>
    <message>
        <source>New measurements were loaded: calibrate again in the Forces dock to use mu(I); the paper&apos;s mu is chosen until then</source>
        <translation>De nouvelles mesures ont été chargées : recalibrez dans le panneau Forces pour utiliser mu(I) ; le mu de l&apos;article est choisi d&apos;ici là</translation>
    </message>
</context>
<context>
    <name>evmc::app::Renderer</name>
    <message>
        <source>cannot create an OpenGL 3.3 core context</source>
        <translation>impossible de créer un contexte OpenGL 3.3 core</translation>
    </message>
    <message>
        <source>cannot make the OpenGL context current</source>
        <translation>impossible d&apos;activer le contexte OpenGL</translation>
    </message>
    <message>
        <source>the OpenGL shaders do not build: %1</source>
        <translation>les shaders OpenGL ne se compilent pas : %1</translation>
    </message>
</context>
<context>
    <name>evmc::app::SettingsDock</name>
    <message>
        <source>Show cube IDs</source>
        <translation>Afficher les ID des cubes</translation>
    </message>
    <message>
        <source>Show magnet IDs and polarities</source>
        <translation>Afficher les ID et polarités des aimants</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>instantané</translation>
    </message>
    <message>
        <source>Animation speed:</source>
        <translation>Vitesse d&apos;animation :</translation>
    </message>
    <message>
        <source>Detailed (frame, connectors, magnets)</source>
        <translation>Détaillé (cadre, connecteurs, aimants)</translation>
    </message>
    <message>
        <source>Proxy (plain cubes, fastest)</source>
        <translation>Simplifié (cubes simples, le plus rapide)</translation>
    </message>
    <message>
        <source>Render fidelity:</source>
        <translation>Niveau de détail :</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Langue :</translation>
    </message>
    <message>
        <source>Show occupancy requirements</source>
        <translation>Afficher les conditions d&apos;occupation</translation>
    </message>
    <message>
        <source>For the maneuver under the mouse or the script&apos;s next one: green cells must be empty, amber cells occupied</source>
        <translation>Pour la manœuvre sous la souris ou la prochaine du script : les cellules vertes doivent être vides, les ambrées occupées</translation>
    </message>
    <message>
        <source>A new language applies from the next start (the window offers to restart).</source>
        <translation>Une nouvelle langue s&apos;applique au prochain démarrage (la fenêtre propose de redémarrer).</translation>
    </message>
    <message>
        <source>Detailed</source>
        <translation>Détaillé</translation>
    </message>
    <message>
        <source>Proxy</source>
        <translation>Simplifié</translation>
    </message>
</context>
<context>
    <name>evmc::app::Viewport</name>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>cube %1 autour de %2 %3</translation>
    </message>
    <message>
        <source>counter-clockwise</source>
        <translation>sens antihoraire</translation>
    </message>
    <message>
        <source>clockwise</source>
        <translation>sens horaire</translation>
    </message>
    <message>
        <source>%1: pivot (180 degrees) on cube %2</source>
        <translation>%1 : pivot (180 degrés) sur le cube %2</translation>
    </message>
    <message>
        <source>%1: traversal (90 degrees) along cube %2 to cube %3</source>
        <translation>%1 : traversée (90 degrés) le long du cube %2 jusqu&apos;au cube %3</translation>
    </message>
    <message>
        <source>%1: not possible: %2</source>
        <translation>%1 : impossible : %2</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refusé : %1</translation>
    </message>
    <message>
        <source>Pivot of cube %1 on cube %2</source>
        <translation>Pivot du cube %1 sur le cube %2</translation>
    </message>
    <message>
        <source>Traversal of cube %1 along cube %2</source>
        <translation>Traversée du cube %1 le long du cube %2</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is not available: %1</source>
        <translation>OpenGL 3.3 n&apos;est pas disponible : %1</translation>
    </message>
    <message>
        <source>Cannot add a cube: %1</source>
        <translation>Impossible d&apos;ajouter un cube : %1</translation>
    </message>
    <message>
        <source>Cannot remove cube %1: %2</source>
        <translation>Impossible de retirer le cube %1 : %2</translation>
    </message>
    <message>
        <source>Cube %1 at %2</source>
        <translation>Cube %1 en %2</translation>
    </message>
    <message>
        <source>Cannot move the selection: %1</source>
        <translation>Impossible de déplacer la sélection : %1</translation>
    </message>
    <message>
        <source>Cannot remove the selection: %1</source>
        <translation>Impossible de retirer la sélection : %1</translation>
    </message>
    <message>
        <source>%1 of cube %2, phase %3 of 3: %4</source>
        <translation>%1 du cube %2, phase %3 sur 3 : %4</translation>
    </message>
    <message>
        <source>Pivot</source>
        <translation>Pivot</translation>
    </message>
    <message>
        <source>Traversal</source>
        <translation>Traversée</translation>
    </message>
    <message>
        <source>must be empty</source>
        <translation>doit être vide</translation>
    </message>
    <message>
        <source>must be occupied</source>
        <translation>doit être occupée</translation>
    </message>
    <message>
        <source>A run is being streamed: the view follows it.</source>
        <translation>Une exécution est en cours d&apos;envoi : la vue la suit.</translation>
    </message>
    <message>
        <source>%1: recorded as step %2</source>
        <translation>%1 : enregistré comme étape %2</translation>
    </message>
    <message>
        <source>%1: preview only, recording is off (the script is unchanged)</source>
        <translation>%1 : aperçu seulement, l&apos;enregistrement est désactivé (le script est inchangé)</translation>
    </message>
    <message>
        <source>Run stopped at step %1: every magnet off</source>
        <translation>Exécution arrêtée à l&apos;étape %1 : tous les aimants éteints</translation>
    </message>
    <message>
        <source>target of the plan</source>
        <translation>cible du plan</translation>
    </message>
</context>
<context>
    <name>evmc::app::cli::Text</name>
    <message>
        <source>Time the 3D renderer on N cubes and print milliseconds per frame</source>
        <translation>Chronométrer le rendu 3D sur N cubes et afficher les millisecondes par image</translation>
    </message>
    <message>
        <source>Validate a shape or script file and report every error</source>
        <translation>Valider un fichier de forme ou de script et signaler chaque erreur</translation>
    </message>
    <message>
        <source>Decode a 16-bit command word</source>
        <translation>Décoder un mot de commande de 16 bits</translation>
    </message>
    <message>
        <source>Encode a magnet command as a 16-bit word</source>
        <translation>Encoder une commande d&apos;aimant en mot de 16 bits</translation>
    </message>
    <message>
        <source>Write a script&apos;s timed command schedule as a C header or CSV</source>
        <translation>Écrire la séquence temporisée des commandes d&apos;un script en en-tête C ou en CSV</translation>
    </message>
    <message>
        <source>Render a configuration to an image with the 3D renderer</source>
        <translation>Rendre une configuration en image avec le moteur 3D</translation>
    </message>
    <message>
        <source>Replay a script and print every maneuver&apos;s magnet assignments</source>
        <translation>Rejouer un script et afficher les affectations d&apos;aimants de chaque manœuvre</translation>
    </message>
    <message>
        <source>Stream a script to the transmitter over a serial port</source>
        <translation>Transmettre un script à l&apos;émetteur par un port série</translation>
    </message>
    <message>
        <source>Usage: evmc [command] [options]</source>
        <translation>Usage : evmc [commande] [options]</translation>
    </message>
    <message>
        <source>Without a command, evmc opens the main window.</source>
        <translation>Sans commande, evmc ouvre la fenêtre principale.</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Commandes :</translation>
    </message>
    <message>
        <source>Run &apos;evmc &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Lancez &apos;evmc &lt;commande&gt; --help&apos; pour voir les options d&apos;une commande.</translation>
    </message>
    <message>
        <source>Exit codes: 0 success, 1 illegal maneuver, 2 bad input, 3 run-time failure.</source>
        <translation>Codes de sortie : 0 succès, 1 manœuvre illégale, 2 entrée invalide, 3 échec à l&apos;exécution.</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in %1</source>
        <translation>
            <numerusform>%n erreur dans %1</numerusform>
            <numerusform>%n erreurs dans %1</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>commande inconnue &apos;%1&apos;</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in the coil file %1</source>
        <translation>
            <numerusform>%n erreur dans le fichier de bobine %1</numerusform>
            <numerusform>%n erreurs dans le fichier de bobine %1</numerusform>
        </translation>
    </message>
    <message>
        <source>evmc coil info: the electromagnet&apos;s wire length, resistance, copper mass, inductance, time constant and power. Without --coil, the paper&apos;s coil (800 turns of 34 AWG on a 3.25 x 55.5 mm Fair-Rite 77 rod).</source>
        <translation>evmc coil info : longueur de fil, résistance, masse de cuivre, inductance, constante de temps et puissance de l&apos;électroaimant. Sans --coil, la bobine de l&apos;article (800 spires de fil 34 AWG sur un barreau Fair-Rite 77 de 3.25 x 55.5 mm).</translation>
    </message>
    <message>
        <source>The subcommand (info)</source>
        <translation>La sous-commande (info)</translation>
    </message>
    <message>
        <source>Coil file (JSON, see docs/forces.md)</source>
        <translation>Fichier de bobine (JSON, voir docs/forces.md)</translation>
    </message>
    <message>
        <source>Supply voltage for current and power (default: the drive current)</source>
        <translation>Tension d&apos;alimentation pour le courant et la puissance (par défaut : le courant de fonctionnement)</translation>
    </message>
    <message>
        <source>usage: evmc coil info [--coil FILE] [--voltage V] (see &apos;evmc coil --help&apos;)</source>
        <translation>usage : evmc coil info [--coil FILE] [--voltage V] (voir &apos;evmc coil --help&apos;)</translation>
    </message>
    <message>
        <source>--voltage &apos;%1&apos; is not a positive number of volts</source>
        <translation>--voltage &apos;%1&apos; n&apos;est pas un nombre positif de volts</translation>
    </message>
    <message>
        <source>Coil: %1 turns in %2 layer(s) of %3 AWG on a %4 mm x %5 mm core</source>
        <translation>Bobine : %1 spires en %2 couche(s) de %3 AWG sur un noyau de %4 mm x %5 mm</translation>
    </message>
    <message>
        <source>wire: %1 mm copper, %2 mm insulated; pitch %3 mm; %4 turns per layer</source>
        <translation>fil : %1 mm cuivre, %2 mm isolé ; pas %3 mm ; %4 spires par couche</translation>
    </message>
    <message>
        <source>winding: %1 mm long, filament radius %2 mm (first layer), outside radius %3 mm</source>
        <translation>enroulement : %1 mm de long, rayon du filament %2 mm (première couche), rayon extérieur %3 mm</translation>
    </message>
    <message>
        <source>Wire length: %1 m</source>
        <translation>Longueur de fil : %1 m</translation>
    </message>
    <message>
        <source>Resistance (copper, 20 C): %1 ohm</source>
        <translation>Résistance (cuivre, 20 C) : %1 ohm</translation>
    </message>
    <message>
        <source>(measured: %1 ohm)</source>
        <translation>(mesurée : %1 ohm)</translation>
    </message>
    <message>
        <source>Copper mass: %1 g</source>
        <translation>Masse de cuivre : %1 g</translation>
    </message>
    <message>
        <source>Inductance (Wheeler): air core %1 mH, with the rod %2 mH (estimate)</source>
        <translation>Inductance (Wheeler) : bobine à air %1 mH, avec le barreau %2 mH (estimation)</translation>
    </message>
    <message>
        <source>(measured: %1 mH)</source>
        <translation>(mesurée : %1 mH)</translation>
    </message>
    <message>
        <source>Time constant L/R: %1 ms (%2)</source>
        <translation>Constante de temps L/R : %1 ms (%2)</translation>
    </message>
    <message>
        <source>measured L and R</source>
        <translation>L et R mesurées</translation>
    </message>
    <message>
        <source>estimated values</source>
        <translation>valeurs estimées</translation>
    </message>
    <message>
        <source>Core: demagnetizing factor %1, apparent permeability %2 (initial %3), saturation %4 T; effective mu for forces %5</source>
        <translation>Noyau : facteur de démagnétisation %1, perméabilité apparente %2 (initiale %3), saturation %4 T ; mu effectif pour les forces %5</translation>
    </message>
    <message>
        <source>At %1 V: %2 A, %3 W (R = %4 ohm)</source>
        <translation>À %1 V : %2 A, %3 W (R = %4 ohm)</translation>
    </message>
    <message>
        <source>At the drive current: %1 V for %2 A, %3 W (R = %4 ohm)</source>
        <translation>Au courant de fonctionnement : %1 V pour %2 A, %3 W (R = %4 ohm)</translation>
    </message>
    <message>
        <source>Steady state reached (99 %) after %1 ms</source>
        <translation>Régime permanent atteint (99 %) après %1 ms</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Remarque : %1</translation>
    </message>
    <message>
        <source>Usage: evmc encode CUBE MAGNET POLARITY</source>
        <translation>Usage : evmc encode CUBE MAGNET POLARITY</translation>
    </message>
    <message>
        <source>Prints the 16-bit signed command word for cube ID 1..511, magnet ID 1..12 and polarity -1, 0 or +1.</source>
        <translation>Affiche le mot de commande signé de 16 bits pour l&apos;ID de cube 1..511, l&apos;ID d&apos;aimant 1..12 et la polarité -1, 0 ou +1.</translation>
    </message>
    <message>
        <source>encode takes three arguments: CUBE MAGNET POLARITY (see &apos;evmc encode --help&apos;)</source>
        <translation>encode prend trois arguments : CUBE MAGNET POLARITY (voir &apos;evmc encode --help&apos;)</translation>
    </message>
    <message>
        <source>CUBE &apos;%1&apos; is not a cube ID in 1..%2</source>
        <translation>CUBE &apos;%1&apos; n&apos;est pas un ID de cube dans 1..%2</translation>
    </message>
    <message>
        <source>MAGNET &apos;%1&apos; is not a magnet ID in 1..12</source>
        <translation>MAGNET &apos;%1&apos; n&apos;est pas un ID d&apos;aimant dans 1..12</translation>
    </message>
    <message>
        <source>POLARITY &apos;%1&apos; is not -1, 0 or +1</source>
        <translation>POLARITY &apos;%1&apos; ne vaut pas -1, 0 ou +1</translation>
    </message>
    <message>
        <source>Usage: evmc decode VALUE</source>
        <translation>Usage : evmc decode VALUE</translation>
    </message>
    <message>
        <source>Decodes a 16-bit command word, given as a signed decimal (-32768..32767) or as hex (0x0000..0xFFFF).</source>
        <translation>Décode un mot de commande de 16 bits, donné en décimal signé (-32768..32767) ou en hexadécimal (0x0000..0xFFFF).</translation>
    </message>
    <message>
        <source>decode takes one argument: VALUE (see &apos;evmc decode --help&apos;)</source>
        <translation>decode prend un argument : VALUE (voir &apos;evmc decode --help&apos;)</translation>
    </message>
    <message>
        <source>VALUE &apos;%1&apos; is not a 16-bit word (-32768..32767 or 0x0000..0xFFFF)</source>
        <translation>VALUE &apos;%1&apos; n&apos;est pas un mot de 16 bits (-32768..32767 ou 0x0000..0xFFFF)</translation>
    </message>
    <message>
        <source>invalid word: cube ID 0 in a magnet command</source>
        <translation>mot invalide : ID de cube 0 dans une commande d&apos;aimant</translation>
    </message>
    <message>
        <source>invalid word: magnet ID outside 1..12</source>
        <translation>mot invalide : ID d&apos;aimant hors de 1..12</translation>
    </message>
    <message>
        <source>invalid word: polarity code 2 is not defined</source>
        <translation>mot invalide : le code de polarité 2 n&apos;est pas défini</translation>
    </message>
    <message>
        <source>invalid word: unknown control opcode</source>
        <translation>mot invalide : opcode de contrôle inconnu</translation>
    </message>
    <message>
        <source>invalid word: reserved bits are set</source>
        <translation>mot invalide : des bits réservés sont positionnés</translation>
    </message>
    <message>
        <source>every cube</source>
        <translation>tous les cubes</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>cube %1</translation>
    </message>
    <message>
        <source>control %1 for %2</source>
        <translation>commande de contrôle %1 pour %2</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3</source>
        <translation>cube %1 aimant %2 polarité %3</translation>
    </message>
    <message>
        <source>Writes the timed command schedule of a script: every magnet command in its message slot, as a C header (an array to flash into a microcontroller) or as CSV.</source>
        <translation>Écrit la séquence temporisée des commandes d&apos;un script : chaque commande d&apos;aimant dans son créneau de message, en en-tête C (un tableau à flasher dans un microcontrôleur) ou en CSV.</translation>
    </message>
    <message>
        <source>Script file (.json)</source>
        <translation>Fichier de script (.json)</translation>
    </message>
    <message>
        <source>c-header or csv</source>
        <translation>c-header ou csv</translation>
    </message>
    <message>
        <source>Write to OUT instead of the standard output</source>
        <translation>Écrire dans OUT au lieu de la sortie standard</translation>
    </message>
    <message>
        <source>Message slot in ms (default 20)</source>
        <translation>Créneau de message en ms (20 par défaut)</translation>
    </message>
    <message>
        <source>export-commands takes one FILE (see &apos;evmc export-commands --help&apos;)</source>
        <translation>export-commands prend un argument FILE (voir &apos;evmc export-commands --help&apos;)</translation>
    </message>
    <message>
        <source>--format c-header|csv is required</source>
        <translation>--format c-header|csv est obligatoire</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not c-header or csv</source>
        <translation>--format &apos;%1&apos; n&apos;est ni c-header ni csv</translation>
    </message>
    <message>
        <source>--slot-ms &apos;%1&apos; is not a number from %2 to 255</source>
        <translation>--slot-ms &apos;%1&apos; n&apos;est pas un nombre de %2 à 255</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>Coil file (JSON; default: the paper&apos;s coil)</source>
        <translation>Fichier de bobine (JSON ; par défaut : la bobine de l&apos;article)</translation>
    </message>
    <message>
        <source>edge (side by side, as in a cube edge; default) or coaxial</source>
        <translation>edge (côte à côte, comme dans une arête de cube ; par défaut) ou coaxial</translation>
    </message>
    <message>
        <source>loops (semi-analytic, default) or ampere (the paper&apos;s sum)</source>
        <translation>loops (semi-analytique, par défaut) ou ampere (la somme de l&apos;article)</translation>
    </message>
    <message>
        <source>Ampere elements per coil (default 8000, the paper&apos;s)</source>
        <translation>Éléments d&apos;Ampère par bobine (8000 par défaut, comme dans l&apos;article)</translation>
    </message>
    <message>
        <source>helix (default) or loops: the wire path</source>
        <translation>helix (par défaut) ou loops : le chemin du fil</translation>
    </message>
    <message>
        <source>mu (the paper&apos;s effective permeability; default), physical or air</source>
        <translation>mu (perméabilité effective de l&apos;article ; par défaut), physical ou air</translation>
    </message>
    <message>
        <source>Constant effective permeability (default: the coil&apos;s, 874)</source>
        <translation>Perméabilité effective constante (par défaut : celle de la bobine, 874)</translation>
    </message>
    <message>
        <source>mu(I) from a fit.json written by &apos;evmc forces calibrate&apos;</source>
        <translation>mu(I) issu d&apos;un fit.json écrit par &apos;evmc forces calibrate&apos;</translation>
    </message>
    <message>
        <source>Threads (default: all cores)</source>
        <translation>Threads (par défaut : tous les cœurs)</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>impossible d&apos;ouvrir &apos;%1&apos; : %2</translation>
    </message>
    <message>
        <source>%1: no &quot;coefficients&quot; array (a fit.json from &apos;evmc forces calibrate&apos;)</source>
        <translation>%1 : pas de tableau &quot;coefficients&quot; (un fit.json de &apos;evmc forces calibrate&apos;)</translation>
    </message>
    <message>
        <source>%1:%2:%3: not valid JSON: %4</source>
        <translation>%1:%2:%3 : JSON non valide : %4</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: expected a number</source>
        <translation>%1:%2:%3 : coefficients : nombre attendu</translation>
    </message>
    <message>
        <source>--arrangement &apos;%1&apos; is not edge or coaxial</source>
        <translation>--arrangement &apos;%1&apos; n&apos;est ni edge ni coaxial</translation>
    </message>
    <message>
        <source>--method &apos;%1&apos; is not loops or ampere</source>
        <translation>--method &apos;%1&apos; n&apos;est ni loops ni ampere</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu, physical or air</source>
        <translation>--core &apos;%1&apos; n&apos;est pas mu, physical ou air</translation>
    </message>
    <message>
        <source>--filament &apos;%1&apos; is not helix or loops</source>
        <translation>--filament &apos;%1&apos; n&apos;est ni helix ni loops</translation>
    </message>
    <message>
        <source>--threads &apos;%1&apos; is not a number of 0..256</source>
        <translation>--threads &apos;%1&apos; n&apos;est pas un nombre dans 0..256</translation>
    </message>
    <message>
        <source>give --mu or --fit, not both</source>
        <translation>indiquez --mu ou --fit, pas les deux</translation>
    </message>
    <message>
        <source>at a gap of %1 mm: %2</source>
        <translation>à un écart de %1 mm : %2</translation>
    </message>
    <message>
        <source>Force between two coils over a range of gaps at one current (both coils at that current, like polarities). force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>Force entre deux bobines sur une plage d&apos;écarts à un courant donné (les deux bobines à ce courant, polarités identiques). force_N est orientée selon la droite de la bobine 1 vers la bobine 2 : positive, elle est répulsive.</translation>
    </message>
    <message>
        <source>Gaps in mm: FROM:TO:STEP or a list (default 0.5:20:0.5)</source>
        <translation>Écarts en mm : FROM:TO:STEP ou une liste (0.5:20:0.5 par défaut)</translation>
    </message>
    <message>
        <source>Current in A (default: the coil&apos;s, 1.2)</source>
        <translation>Courant en A (par défaut : celui de la bobine, 1.2)</translation>
    </message>
    <message>
        <source>CSV output (default: standard output)</source>
        <translation>Sortie CSV (par défaut : sortie standard)</translation>
    </message>
    <message>
        <source>Plot of force against gap (.png or .pdf)</source>
        <translation>Graphique de la force en fonction de l&apos;écart (.png ou .pdf)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not FROM:TO:STEP or a list of millimetres</source>
        <translation>--gap &apos;%1&apos; n&apos;est ni FROM:TO:STEP ni une liste de millimètres</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not a number of amperes</source>
        <translation>--current &apos;%1&apos; n&apos;est pas un nombre d&apos;ampères</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s) by the %1 method in %2 s; wrote %3</source>
        <translation>
            <numerusform>%n écart par la méthode %1 en %2 s ; %3 écrit</numerusform>
            <numerusform>%n écarts par la méthode %1 en %2 s ; %3 écrit</numerusform>
        </translation>
    </message>
    <message>
        <source>Force between two coils (%1, %2 A, core: %3)</source>
        <translation>Force entre deux bobines (%1, %2 A, noyau : %3)</translation>
    </message>
    <message>
        <source>gap (mm)</source>
        <translation>écart (mm)</translation>
    </message>
    <message>
        <source>force (mN, &gt; 0 repels)</source>
        <translation>force (mN, &gt; 0 répulsive)</translation>
    </message>
    <message>
        <source>%1 method</source>
        <translation>méthode %1</translation>
    </message>
    <message>
        <source>Builds (or confirms up to date) a cached force table over gap x current, which the physics preview interpolates. Like polarities; force along coil 1 -&gt; coil 2.</source>
        <translation>Construit (ou confirme à jour) une table de forces en cache sur écart x courant, que l&apos;aperçu physique interpole. Polarités identiques ; force selon bobine 1 -&gt; bobine 2.</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5:20:0.5)</source>
        <translation>Écarts en mm (0.5:20:0.5 par défaut)</translation>
    </message>
    <message>
        <source>Currents in A (default 0:1.2:0.05)</source>
        <translation>Courants en A (0:1.2:0.05 par défaut)</translation>
    </message>
    <message>
        <source>The table file (CSV)</source>
        <translation>Le fichier de table (CSV)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; needs at least two gaps in millimetres</source>
        <translation>--gap &apos;%1&apos; nécessite au moins deux écarts en millimètres</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not FROM:TO:STEP or a list of amperes</source>
        <translation>--current &apos;%1&apos; n&apos;est ni FROM:TO:STEP ni une liste d&apos;ampères</translation>
    </message>
    <message>
        <source>forces table needs --out FILE</source>
        <translation>forces table nécessite --out FILE</translation>
    </message>
    <message>
        <source>cannot save the table: %1</source>
        <translation>impossible d&apos;enregistrer la table : %1</translation>
    </message>
    <message>
        <source>Built %1 (%2 gaps x %3 currents) in %4 s</source>
        <translation>%1 construit (%2 écarts x %3 courants) en %4 s</translation>
    </message>
    <message>
        <source>%1 is up to date (%2 gaps x %3 currents); checked in %4 s</source>
        <translation>%1 est à jour (%2 écarts x %3 courants) ; vérifié en %4 s</translation>
    </message>
    <message>
        <source>Usage: evmc forces &lt;subcommand&gt; [options] (&apos;evmc forces &lt;subcommand&gt; --help&apos; for its options)</source>
        <translation>Usage : evmc forces &lt;sous-commande&gt; [options] (&apos;evmc forces &lt;sous-commande&gt; --help&apos; pour ses options)</translation>
    </message>
    <message>
        <source>force over a range of gaps at one current (CSV, plot)</source>
        <translation>force sur une plage d&apos;écarts à un courant donné (CSV, graphique)</translation>
    </message>
    <message>
        <source>fit mu(I) to measured forces (CSV: current_A, gap_mm, force_N, trial)</source>
        <translation>ajuster mu(I) aux forces mesurées (CSV : current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>the Ampere sum against the loop method at 10, 40, 160 elements per turn</source>
        <translation>la somme d&apos;Ampère comparée à la méthode des boucles à 10, 40, 160 éléments par spire</translation>
    </message>
    <message>
        <source>build the cached gap x current force table the preview reads</source>
        <translation>construire la table de forces en cache (écart x courant) que lit l&apos;aperçu</translation>
    </message>
    <message>
        <source>write a synthetic measurement file for trying calibrate</source>
        <translation>écrire un fichier de mesures synthétiques pour essayer calibrate</translation>
    </message>
    <message>
        <source>Image file to write (PNG, JPEG, ...).</source>
        <translation>Fichier image à écrire (PNG, JPEG, ...).</translation>
    </message>
    <message>
        <source>Image size, default 1024x768.</source>
        <translation>Taille de l&apos;image, 1024x768 par défaut.</translation>
    </message>
    <message>
        <source>Label every cube with its ID.</source>
        <translation>Étiqueter chaque cube avec son ID.</translation>
    </message>
    <message>
        <source>Label the magnets with their IDs.</source>
        <translation>Étiqueter les aimants avec leurs ID.</translation>
    </message>
    <message>
        <source>proxy or detailed (default).</source>
        <translation>proxy ou detailed (par défaut).</translation>
    </message>
    <message>
        <source>Usage: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</source>
        <translation>Usage : evmc render FICHIER --out IMAGE [--size LxH] [--ids] [--magnets] [--fidelity proxy|detailed]</translation>
    </message>
    <message>
        <source>Renders a project, script or shape with the application&apos;s renderer (needs a display, e.g. xvfb-run).</source>
        <translation>Rend un projet, un script ou une forme avec le moteur de l&apos;application (nécessite un affichage, par ex. xvfb-run).</translation>
    </message>
    <message>
        <source>render takes one FILE (see &apos;evmc render --help&apos;)</source>
        <translation>render prend un FICHIER (voir &apos;evmc render --help&apos;)</translation>
    </message>
    <message>
        <source>render needs --out IMAGE</source>
        <translation>render nécessite --out IMAGE</translation>
    </message>
    <message>
        <source>--size &apos;%1&apos; is not WxH with each side in 16..8192</source>
        <translation>--size &apos;%1&apos; n&apos;est pas LxH avec chaque côté dans 16..8192</translation>
    </message>
    <message>
        <source>--fidelity &apos;%1&apos; is neither proxy nor detailed</source>
        <translation>--fidelity &apos;%1&apos; n&apos;est ni proxy ni detailed</translation>
    </message>
    <message>
        <source>cannot tell the image format of &apos;%1&apos; (use .png, .jpg, ...)</source>
        <translation>format d&apos;image de &apos;%1&apos; inconnu (utilisez .png, .jpg, ...)</translation>
    </message>
    <message numerus="yes">
        <source>wrote %1 (%2x%3, %n cube(s))</source>
        <translation>
            <numerusform>%1 écrit (%2x%3, %n cube)</numerusform>
            <numerusform>%1 écrit (%2x%3, %n cubes)</numerusform>
        </translation>
    </message>
    <message>
        <source>Number of cubes (a solid block), default 1000.</source>
        <translation>Nombre de cubes (un bloc plein), 1000 par défaut.</translation>
    </message>
    <message>
        <source>Frames to time, default 100.</source>
        <translation>Images à chronométrer, 100 par défaut.</translation>
    </message>
    <message>
        <source>Frame size, default 1280x800.</source>
        <translation>Taille d&apos;image, 1280x800 par défaut.</translation>
    </message>
    <message>
        <source>--cubes &apos;%1&apos; is not a number in 1..1000000</source>
        <translation>--cubes &apos;%1&apos; n&apos;est pas un nombre dans 1..1000000</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not a number in 1..100000</source>
        <translation>--frames &apos;%1&apos; n&apos;est pas un nombre dans 1..100000</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3 duty %4 (%5)</source>
        <translation>cube %1 aimant %2 polarité %3 rapport cyclique %4 (%5)</translation>
    </message>
    <message>
        <source>word %1 (%2)</source>
        <translation>mot %1 (%2)</translation>
    </message>
    <message>
        <source>no word: cube ID above 511</source>
        <translation>pas de mot : ID de cube supérieur à 511</translation>
    </message>
    <message>
        <source>pivot (180 degrees)</source>
        <translation>pivot (180 degrés)</translation>
    </message>
    <message>
        <source>traversal (90 degrees)</source>
        <translation>traversée (90 degrés)</translation>
    </message>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>cube %1 autour de %2 %3</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>sur le cube %1</translation>
    </message>
    <message>
        <source>Replays a script on the motion rules and prints, per maneuver, the request, the resolved kind, pivot and destination cells, and each phase&apos;s magnet assignments with their encoded commands. An illegal step is reported with its number after the steps that ran; the exit code is then 1.</source>
        <translation>Rejoue un script selon les règles de mouvement et affiche, pour chaque manœuvre, la requête, le type résolu, les cellules pivot et de destination, et les affectations d&apos;aimants de chaque phase avec leurs commandes encodées. Une étape illégale est signalée avec son numéro après les étapes exécutées ; le code de sortie vaut alors 1.</translation>
    </message>
    <message>
        <source>Script (.json) or shape (.json, .csv) file</source>
        <translation>Fichier de script (.json) ou de forme (.json, .csv)</translation>
    </message>
    <message>
        <source>Output format: text, json or csv (default text)</source>
        <translation>Format de sortie : text, json ou csv (text par défaut)</translation>
    </message>
    <message>
        <source>run-script takes one FILE (see &apos;evmc run-script --help&apos;)</source>
        <translation>run-script prend un argument FILE (voir &apos;evmc run-script --help&apos;)</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not text, json or csv</source>
        <translation>--format &apos;%1&apos; n&apos;est pas text, json ou csv</translation>
    </message>
    <message>
        <source>step %1 (%2, line %3) is illegal: %4</source>
        <translation>l&apos;étape %1 (%2, ligne %3) est illégale : %4</translation>
    </message>
    <message>
        <source>Script: %1 (%2 cubes, %3 maneuvers)</source>
        <translation>Script : %1 (%2 cubes, %3 manœuvres)</translation>
    </message>
    <message>
        <source>Step %1 at %2 s: %3</source>
        <translation>Étape %1 à %2 s : %3</translation>
    </message>
    <message>
        <source>%1 on cube %2 (pivot cell %3), caught by cube %4; cell %5 -&gt; %6</source>
        <translation>%1 sur le cube %2 (cellule pivot %3), capturé par le cube %4 ; cellule %5 -&gt; %6</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 s)</translation>
    </message>
    <message>
        <source>Release (all off)</source>
        <translation>Relâchement (tout éteint)</translation>
    </message>
    <message>
        <source>%1 of %2 maneuvers ran, %3 s in all.</source>
        <translation>%1 manœuvres sur %2 exécutées, %3 s au total.</translation>
    </message>
    <message>
        <source>Usage: evmc check FILE...</source>
        <translation>Usage : evmc check FILE...</translation>
    </message>
    <message>
        <source>Validates shape and script files (.json, .csv) and reports every error with its file, line, column and field. A script is also replayed, so an illegal maneuver is reported too.</source>
        <translation>Valide les fichiers de forme et de script (.json, .csv) et signale chaque erreur avec son fichier, sa ligne, sa colonne et son champ. Un script est aussi rejoué, de sorte qu&apos;une manœuvre illégale est également signalée.</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n error(s)</source>
        <translation>
            <numerusform>%1 : %n erreur</numerusform>
            <numerusform>%1 : %n erreurs</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: step %2 of %3 is illegal</source>
        <translation>%1 : l&apos;étape %2 sur %3 est illégale</translation>
    </message>
    <message>
        <source>%1: OK (%2 cubes, %3 maneuvers)</source>
        <translation>%1 : OK (%2 cubes, %3 manœuvres)</translation>
    </message>
    <message>
        <source>Serial port or pty path</source>
        <translation>Port série ou chemin de pty</translation>
    </message>
    <message>
        <source>Start at once instead of waiting for the button</source>
        <translation>Démarrer immédiatement au lieu d&apos;attendre le bouton</translation>
    </message>
    <message>
        <source>Write every frame sent and received, with times, to FILE</source>
        <translation>Écrire chaque trame envoyée et reçue, avec horodatage, dans FILE</translation>
    </message>
    <message>
        <source>Baud rate (default 115200)</source>
        <translation>Débit en bauds (115200 par défaut)</translation>
    </message>
    <message>
        <source>Send only maneuver N (1-based)</source>
        <translation>N&apos;envoyer que la manœuvre N (numérotée à partir de 1)</translation>
    </message>
    <message>
        <source>Leave DTR low (no reset of a Nano on open)</source>
        <translation>Laisser DTR à l&apos;état bas (pas de réinitialisation d&apos;un Nano à l&apos;ouverture)</translation>
    </message>
    <message>
        <source>Seconds to wait for the first answer (default 4)</source>
        <translation>Secondes d&apos;attente de la première réponse (4 par défaut)</translation>
    </message>
    <message>
        <source>stream needs --port PATH and --script FILE (see &apos;evmc stream --help&apos;)</source>
        <translation>stream nécessite --port PATH et --script FILE (voir &apos;evmc stream --help&apos;)</translation>
    </message>
    <message>
        <source>--baud &apos;%1&apos; is not a positive number</source>
        <translation>--baud &apos;%1&apos; n&apos;est pas un nombre positif</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step number (1, 2, ...)</source>
        <translation>--step &apos;%1&apos; n&apos;est pas un numéro d&apos;étape (1, 2, ...)</translation>
    </message>
    <message>
        <source>--boot-wait &apos;%1&apos; is not a number of seconds up to 60</source>
        <translation>--boot-wait &apos;%1&apos; n&apos;est pas un nombre de secondes jusqu&apos;à 60</translation>
    </message>
    <message>
        <source>%1: the script has no magnet commands to send</source>
        <translation>%1 : le script n&apos;a aucune commande d&apos;aimant à envoyer</translation>
    </message>
    <message>
        <source>Transmitter on %1 answered; sending %2 commands in %3 slots of %4 ms (%5 s).</source>
        <translation>L&apos;émetteur sur %1 a répondu ; envoi de %2 commandes dans %3 créneaux de %4 ms (%5 s).</translation>
    </message>
    <message>
        <source>Armed: press the transmitter&apos;s trigger button to start.</source>
        <translation>Armé : appuyez sur le bouton de déclenchement de l&apos;émetteur pour démarrer.</translation>
    </message>
    <message>
        <source>slot %1 of %2, %3 of %4 commands uploaded</source>
        <translation>créneau %1 sur %2, %3 commandes sur %4 téléversées</translation>
    </message>
    <message>
        <source>interrupted: aborting, every magnet off</source>
        <translation>interrompu : abandon, tous les aimants éteints</translation>
    </message>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>moyenne mesurée +- 1 écart-type</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>mesuré (brut)</translation>
    </message>
    <message>
        <source>plot file &apos;%1&apos; must end in .png or .pdf</source>
        <translation>le fichier de graphique &apos;%1&apos; doit se terminer par .png ou .pdf</translation>
    </message>
    <message>
        <source>no display: this command needs an X or Wayland display for OpenGL (for example run it under xvfb-run)</source>
        <translation>pas d&apos;affichage : cette commande nécessite un affichage X ou Wayland pour OpenGL (par exemple, lancez-la sous xvfb-run)</translation>
    </message>
    <message>
        <source>Show an electromagnet coil&apos;s resistance, wire length, mass, power and time constant</source>
        <translation>Afficher la résistance, la longueur de fil, la masse, la puissance et la constante de temps d&apos;une bobine d&apos;électroaimant</translation>
    </message>
    <message>
        <source>Least-squares fit of the effective permeability mu(I) = c0 + c1 I + ... to measured forces (CSV columns current_A, gap_mm, force_N, trial; force_N the magnitude), with residuals, compared with the physical core model. The air-core force comes from --method (default loops).</source>
        <translation>Ajustement par moindres carrés de la perméabilité effective mu(I) = c0 + c1 I + ... aux forces mesurées (colonnes CSV current_A, gap_mm, force_N, trial ; force_N en valeur absolue), avec les résidus, comparé au modèle physique du noyau. La force sans noyau provient de --method (loops par défaut).</translation>
    </message>
    <message>
        <source>Measured forces</source>
        <translation>Forces mesurées</translation>
    </message>
    <message>
        <source>Degree of mu(I) (default 2)</source>
        <translation>Degré de mu(I) (2 par défaut)</translation>
    </message>
    <message>
        <source>The fit (JSON; &apos;forces sweep --fit&apos; reads it)</source>
        <translation>L&apos;ajustement (JSON ; lu par &apos;forces sweep --fit&apos;)</translation>
    </message>
    <message>
        <source>Plot like the paper&apos;s force figure (.png or .pdf)</source>
        <translation>Graphique comme la figure des forces de l&apos;article (.png ou .pdf)</translation>
    </message>
    <message>
        <source>forces calibrate takes one MEASURED.csv</source>
        <translation>forces calibrate prend un MEASURED.csv</translation>
    </message>
    <message>
        <source>--degree &apos;%1&apos; is not a whole number of 0..6</source>
        <translation>--degree &apos;%1&apos; n&apos;est pas un entier dans 0..6</translation>
    </message>
    <message>
        <source>%1: %2 rows, %3 currents</source>
        <translation>%1 : %2 lignes, %3 courants</translation>
    </message>
    <message>
        <source>mu(I) = %1</source>
        <translation>mu(I) = %1</translation>
    </message>
    <message>
        <source>Weighted least squares: each row by 1 / sigma_N^2, its stated uncertainty</source>
        <translation>Moindres carrés pondérés : chaque ligne par 1 / sigma_N^2, son incertitude déclarée</translation>
    </message>
    <message>
        <source>mu(%1 A) = %2; rms residual %3 mN; R^2 = %4</source>
        <translation>mu(%1 A) = %2 ; résidu RMS %3 mN ; R^2 = %4</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 écrit</translation>
    </message>
    <message>
        <source>Force vs current at %1 mm</source>
        <translation>Force en fonction du courant à %1 mm</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>courant (A)</translation>
    </message>
    <message>
        <source>Force vs gap at %1 A</source>
        <translation>Force en fonction de l&apos;écart à %1 A</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>force (mN)</translation>
    </message>
    <message>
        <source>fitted mu(I)</source>
        <translation>mu(I) ajusté</translation>
    </message>
    <message>
        <source>physical core model</source>
        <translation>modèle physique du noyau</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against the semi-analytic loop method at several elements per turn (air core, like polarities, 1 A). The paper used 10 per turn; 160 per turn on the paper&apos;s coil sums 16 billion pairs per gap and takes seconds.</source>
        <translation>La somme d&apos;Ampère de l&apos;article comparée à la méthode semi-analytique des boucles pour plusieurs nombres d&apos;éléments par spire (sans noyau, polarités identiques, 1 A). L&apos;article utilisait 10 par spire ; 160 par spire sur la bobine de l&apos;article somment 16 milliards de paires par écart et prennent quelques secondes.</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5,1,2,5,10,20)</source>
        <translation>Écarts en mm (0.5,1,2,5,10,20 par défaut)</translation>
    </message>
    <message>
        <source>Elements per turn (default 10,40,160)</source>
        <translation>Éléments par spire (10,40,160 par défaut)</translation>
    </message>
    <message>
        <source>CSV output</source>
        <translation>Sortie CSV</translation>
    </message>
    <message>
        <source>Plot of the error against elements per turn (.png or .pdf)</source>
        <translation>Graphique de l&apos;erreur en fonction des éléments par spire (.png ou .pdf)</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a list of whole numbers</source>
        <translation>--per-turn &apos;%1&apos; n&apos;est pas une liste d&apos;entiers</translation>
    </message>
    <message>
        <source>--per-turn %1: need whole numbers of 3 or more, at most 2 million elements per coil</source>
        <translation>--per-turn %1 : il faut des entiers d&apos;au moins 3, et au plus 2 millions d&apos;éléments par bobine</translation>
    </message>
    <message>
        <source>gap_mm      loops_N</source>
        <translation>gap_mm      loops_N</translation>
    </message>
    <message>
        <source>   %1/turn: error</source>
        <translation>   %1/spire : erreur</translation>
    </message>
    <message>
        <source>gap %1 mm</source>
        <translation>écart %1 mm</translation>
    </message>
    <message>
        <source>(the paper: 10 elements per turn)</source>
        <translation>(article : 10 éléments par spire)</translation>
    </message>
    <message>
        <source>Ampere sum against the loop method</source>
        <translation>Somme d&apos;Ampère comparée à la méthode des boucles</translation>
    </message>
    <message>
        <source>elements per turn</source>
        <translation>éléments par spire</translation>
    </message>
    <message>
        <source>|error| (%)</source>
        <translation>|erreur| (%)</translation>
    </message>
    <message>
        <source>the paper: 10 per turn</source>
        <translation>article : 10 par spire</translation>
    </message>
    <message>
        <source>Random seed (default 1)</source>
        <translation>Graine aléatoire (1 par défaut)</translation>
    </message>
    <message>
        <source>Relative noise SD (default 0.03)</source>
        <translation>Écart-type relatif du bruit (0.03 par défaut)</translation>
    </message>
    <message>
        <source>Absolute noise SD in N (default 2e-5)</source>
        <translation>Écart-type absolu du bruit en N (2e-5 par défaut)</translation>
    </message>
    <message>
        <source>--seed, --noise and --floor take non-negative numbers</source>
        <translation>--seed, --noise et --floor prennent des nombres positifs ou nuls</translation>
    </message>
    <message>
        <source>forces synthesize needs --out FILE</source>
        <translation>forces synthesize nécessite --out FILE</translation>
    </message>
    <message>
        <source>Wrote %1 (synthetic)</source>
        <translation>%1 écrit (synthétique)</translation>
    </message>
    <message>
        <source>Simulate a script&apos;s maneuvers physically (ODE, magnet forces) and report the outcome</source>
        <translation>Simuler physiquement les manœuvres d&apos;un script (ODE, forces magnétiques) et indiquer le résultat</translation>
    </message>
    <message>
        <source>Monte Carlo, %1: %2 trials per maneuver type, misalignment up to %3 mm, current x %4</source>
        <translation>Monte Carlo, %1 : %2 essais par type de manœuvre, désalignement jusqu&apos;à %3 mm, courant x %4</translation>
    </message>
    <message>
        <source>%1/%2 caught (%3 %)</source>
        <translation>%1/%2 capturés (%3 %)</translation>
    </message>
    <message>
        <source>Simulates a script&apos;s maneuvers physically (ODE rigid bodies driven by the magnet forces of the force model, switched by the phase schedule) and reports per maneuver whether the cube was caught, or why not, and how long it took. Exit code 3 when a maneuver fails.</source>
        <translation>Simule physiquement les manœuvres d&apos;un script (corps rigides ODE mus par les forces magnétiques du modèle de force, commutées selon la séquence des phases) et indique pour chaque manœuvre si le cube a été capturé, ou pourquoi pas, et combien de temps cela a pris. Code de sortie 3 si une manœuvre échoue.</translation>
    </message>
    <message>
        <source>Script (.json)</source>
        <translation>Script (.json)</translation>
    </message>
    <message>
        <source>Simulate only step K (1-based)</source>
        <translation>Ne simuler que l&apos;étape K (numérotée à partir de 1)</translation>
    </message>
    <message>
        <source>Simulate every step (the default)</source>
        <translation>Simuler toutes les étapes (par défaut)</translation>
    </message>
    <message>
        <source>Environment: microgravity, airtable or gravity (default microgravity)</source>
        <translation>Environnement : microgravity, airtable ou gravity (microgravity par défaut)</translation>
    </message>
    <message>
        <source>Cubes not in a maneuver: free, anchored or auto (free up to 3 cubes; default)</source>
        <translation>Cubes hors manœuvre : free, anchored ou auto (free jusqu&apos;à 3 cubes ; par défaut)</translation>
    </message>
    <message>
        <source>Write the telemetry as CSV</source>
        <translation>Écrire la télémétrie en CSV</translation>
    </message>
    <message>
        <source>Plot hinge angle over time (.png or .pdf)</source>
        <translation>Tracer l&apos;angle de charnière en fonction du temps (.png ou .pdf)</translation>
    </message>
    <message>
        <source>Monte Carlo success rates with N trials per maneuver type</source>
        <translation>Taux de réussite Monte Carlo avec N essais par type de manœuvre</translation>
    </message>
    <message>
        <source>Largest magnet misalignment, mm (default 0.6; --margins)</source>
        <translation>Désalignement maximal des aimants, mm (0.6 par défaut ; --margins)</translation>
    </message>
    <message>
        <source>Scale every magnet current (default 1)</source>
        <translation>Facteur appliqué à chaque courant d&apos;aimant (1 par défaut)</translation>
    </message>
    <message>
        <source>Also run the 2-link pendulum model and compare angles</source>
        <translation>Exécuter aussi le modèle de pendule à 2 segments et comparer les angles</translation>
    </message>
    <message>
        <source>--env &apos;%1&apos; is not microgravity, airtable or gravity</source>
        <translation>--env &apos;%1&apos; n&apos;est pas microgravity, airtable ou gravity</translation>
    </message>
    <message>
        <source>--structure &apos;%1&apos; is not free, anchored or auto</source>
        <translation>--structure &apos;%1&apos; n&apos;est pas free, anchored ou auto</translation>
    </message>
    <message>
        <source>--current-scale &apos;%1&apos; is not a number from 0 to 2</source>
        <translation>--current-scale &apos;%1&apos; n&apos;est pas un nombre de 0 à 2</translation>
    </message>
    <message>
        <source>--launch-pulse &apos;%1&apos; is not a duration in seconds (0 to 10)</source>
        <translation>--launch-pulse &apos;%1&apos; n&apos;est pas une durée en secondes (0 à 10)</translation>
    </message>
    <message>
        <source>--margins &apos;%1&apos; is not a number of trials (1 to 100000)</source>
        <translation>--margins &apos;%1&apos; n&apos;est pas un nombre d&apos;essais (1 à 100000)</translation>
    </message>
    <message>
        <source>--misalignment-mm &apos;%1&apos; is not a length from 0 to 5 mm</source>
        <translation>--misalignment-mm &apos;%1&apos; n&apos;est pas une longueur de 0 à 5 mm</translation>
    </message>
    <message>
        <source>simulate takes one FILE, or --paper-table or --margins N (see &apos;evmc simulate --help&apos;)</source>
        <translation>simulate prend un argument FILE, ou --paper-table ou --margins N (voir &apos;evmc simulate --help&apos;)</translation>
    </message>
    <message>
        <source>--step and --all exclude each other</source>
        <translation>--step et --all s&apos;excluent mutuellement</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step of %2 (1 to %3)</source>
        <translation>--step &apos;%1&apos; n&apos;est pas une étape de %2 (1 à %3)</translation>
    </message>
    <message>
        <source>%1: %2 cubes, %3, %4 step(s) simulated</source>
        <translation>%1 : %2 cubes, %3, %4 étape(s) simulée(s)</translation>
    </message>
    <message>
        <source>step %1: cube %2 %3: %4</source>
        <translation>étape %1 : cube %2 %3 : %4</translation>
    </message>
    <message>
        <source>caught at %1 s (swing %2 s, arrived at %3 deg/s)</source>
        <translation>capturé à %1 s (bascule %2 s, arrivée à %3 deg/s)</translation>
    </message>
    <message>
        <source>%1 s simulated in %2 s (real-time factor %3)</source>
        <translation>%1 s simulées en %2 s (facteur temps réel %3)</translation>
    </message>
    <message>
        <source>pendulum: %1</source>
        <translation>pendule : %1</translation>
    </message>
    <message>
        <source>2-link pendulum: arrives at %1 s (ODE %2 s); angle RMS difference %3 deg over %4 samples</source>
        <translation>pendule à 2 segments : arrivée à %1 s (ODE %2 s) ; écart RMS d&apos;angle %3 deg sur %4 échantillons</translation>
    </message>
    <message>
        <source>Hinge angle: %1</source>
        <translation>Angle de charnière : %1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>temps (s)</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>angle de charnière (degrés)</translation>
    </message>
    <message>
        <source>Plan maneuvers from a start shape to a target shape (or a SpOC-3 problem)</source>
        <translation>Planifier des manœuvres d&apos;une forme de départ vers une forme cible (ou un problème SpOC-3)</translation>
    </message>
    <message>
        <source>--elements &apos;%1&apos; is not a whole number of 3 to 2,000,000</source>
        <translation>--elements &apos;%1&apos; n&apos;est pas un entier de 3 à 2 000 000</translation>
    </message>
    <message>
        <source>Measurements to draw on the plot (CSV as for calibrate; rows at --current)</source>
        <translation>Mesures à tracer sur le graphique (CSV comme pour calibrate ; lignes à --current)</translation>
    </message>
    <message>
        <source>note: %1 has no rows at %2 A</source>
        <translation>remarque : %1 n&apos;a aucune ligne à %2 A</translation>
    </message>
    <message>
        <source>force (mN; measured: magnitude)</source>
        <translation>force (mN ; mesurée : valeur absolue)</translation>
    </message>
    <message>
        <source>reached the target</source>
        <translation>cible atteinte</translation>
    </message>
    <message>
        <source>stopped at the move cap</source>
        <translation>arrêté à la limite de manœuvres</translation>
    </message>
    <message>
        <source>stuck: found no legal way on</source>
        <translation>bloqué : aucune suite légale trouvée</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>entrée invalide</translation>
    </message>
    <message>
        <source>Target placed at translation %1</source>
        <translation>Cible placée à la translation %1</translation>
    </message>
    <message>
        <source>Parallel: %1 rounds for %2 maneuvers (at most %3 at once); %4 radio messages at 20 ms; %5 s one by one, %6 s in rounds</source>
        <translation>Parallèle : %1 tours pour %2 manœuvres (au plus %3 à la fois) ; %4 messages radio de 20 ms ; %5 s une par une, %6 s par tours</translation>
    </message>
    <message>
        <source>Plans maneuvers from a start configuration to a target shape with the same number of cubes. Every maneuver is legal under the motion rules and the cubes stay face-connected. The plan is written as a script. Exit code 0 when the plan reaches the target, 3 when it stops short (the script is still written and the overlap reported).</source>
        <translation>Planifie des manœuvres d&apos;une configuration de départ vers une forme cible ayant le même nombre de cubes. Chaque manœuvre est légale selon les règles de mouvement et les cubes restent reliés par leurs faces. Le plan est écrit sous forme de script. Code de sortie 0 si le plan atteint la cible, 3 s&apos;il s&apos;arrête avant (le script est tout de même écrit et le recouvrement indiqué).</translation>
    </message>
    <message>
        <source>Start shape or script (its initial cubes)</source>
        <translation>Forme de départ ou script (ses cubes initiaux)</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>Forme cible</translation>
    </message>
    <message>
        <source>Place the target where it overlaps the start most</source>
        <translation>Placer la cible là où elle recouvre le plus le départ</translation>
    </message>
    <message>
        <source>A target cell needs a cube of its type</source>
        <translation>Une cellule cible exige un cube de son type</translation>
    </message>
    <message>
        <source>At most N maneuvers</source>
        <translation>Au plus N manœuvres</translation>
    </message>
    <message>
        <source>Write the plan as a script to FILE</source>
        <translation>Écrire le plan sous forme de script dans FILE</translation>
    </message>
    <message>
        <source>Plan a SpOC-3 problem (DIR with initial.csv, target.csv)</source>
        <translation>Planifier un problème SpOC-3 (DIR contenant initial.csv, target.csv)</translation>
    </message>
    <message>
        <source>Write SpOC-3&apos;s decision vector to FILE</source>
        <translation>Écrire le vecteur de décision SpOC-3 dans FILE</translation>
    </message>
    <message>
        <source>plan takes no positional arguments (see &apos;evmc plan --help&apos;)</source>
        <translation>plan ne prend aucun argument positionnel (voir &apos;evmc plan --help&apos;)</translation>
    </message>
    <message>
        <source>plan needs --out PLAN.json</source>
        <translation>plan nécessite --out PLAN.json</translation>
    </message>
    <message>
        <source>--cap &apos;%1&apos; is not a positive whole number</source>
        <translation>--cap &apos;%1&apos; n&apos;est pas un entier positif</translation>
    </message>
    <message>
        <source>--spoc3 replaces --from and --to</source>
        <translation>--spoc3 remplace --from et --to</translation>
    </message>
    <message>
        <source>cannot read the SpOC-3 problem in %1</source>
        <translation>impossible de lire le problème SpOC-3 dans %1</translation>
    </message>
    <message>
        <source>--chromosome needs --spoc3</source>
        <translation>--chromosome nécessite --spoc3</translation>
    </message>
    <message>
        <source>plan needs --from A and --to B, or --spoc3 DIR</source>
        <translation>plan nécessite --from A et --to B, ou --spoc3 DIR</translation>
    </message>
    <message>
        <source>processor time: %1 ms per frame (all threads)</source>
        <translation>temps processeur : %1 ms par image (tous les threads)</translation>
    </message>
    <message>
        <source>--plot %1: the file must end in .png or .pdf</source>
        <translation>--plot %1 : le fichier doit se terminer par .png ou .pdf</translation>
    </message>
    <message>
        <source>step %1 (cube %2): %3</source>
        <translation>étape %1 (cube %2) : %3</translation>
    </message>
    <message>
        <source>Air table: linear air drag per cube, N s/m (default 0)</source>
        <translation>Table à air : traînée aérodynamique linéaire par cube, N s/m (0 par défaut)</translation>
    </message>
    <message>
        <source>--air-drag &apos;%1&apos; is not a drag coefficient from 0 to 10 N s/m</source>
        <translation>--air-drag &apos;%1&apos; n&apos;est pas un coefficient de traînée de 0 à 10 N s/m</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: %1</source>
        <translation>modèle à masse ponctuelle de l&apos;article : %1</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: arrives at %1 s</source>
        <translation>modèle à masse ponctuelle de l&apos;article : arrivée à %1 s</translation>
    </message>
    <message>
        <source>%1 has no maneuvers to simulate (a shape, not a script)</source>
        <translation>%1 ne contient aucune manœuvre à simuler (une forme, pas un script)</translation>
    </message>
    <message>
        <source>--time &apos;%1&apos; is not a number of seconds between 0 and 86400</source>
        <translation>--time &apos;%1&apos; n&apos;est pas un nombre de secondes entre 0 et 86400</translation>
    </message>
    <message>
        <source>block (default, a solid block), plate (one layer) or tree (random, every cube seen).</source>
        <translation>block (par défaut, un bloc plein), plate (une couche) ou tree (aléatoire, chaque cube visible).</translation>
    </message>
    <message>
        <source>Usage: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</source>
        <translation>Utilisation : evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</translation>
    </message>
    <message>
        <source>Times the renderer on N cubes, one of them turning as in an animation, and prints milliseconds per frame (needs a display, e.g. xvfb-run).</source>
        <translation>Chronomètre le rendu de N cubes, dont l&apos;un tourne comme dans une animation, et affiche les millisecondes par image (nécessite un affichage, p. ex. xvfb-run).</translation>
    </message>
    <message>
        <source>--shape &apos;%1&apos; is none of block, plate, tree</source>
        <translation>--shape &apos;%1&apos; n&apos;est ni block, ni plate, ni tree</translation>
    </message>
    <message>
        <source>%1 cubes (%2, %3 drawn), %4, %5 frames at %6x%7 on %8: %9 ms per frame (%10 frames per second)</source>
        <translation>%1 cubes (%2, %3 dessinés), %4, %5 images en %6x%7 sur %8 : %9 ms par image (%10 images par seconde)</translation>
    </message>
    <message>
        <source>%1 triangles in %2 draw calls per frame</source>
        <translation>%1 triangles en %2 appels de dessin par image</translation>
    </message>
    <message>
        <source>%1: the gap %2 mm is out of range (above 0, up to %3 mm)</source>
        <translation>%1 : l&apos;écart %2 mm est hors limites (au-dessus de 0, jusqu&apos;à %3 mm)</translation>
    </message>
    <message>
        <source>%1: the current %2 A is out of range (-%3 to %3 A)</source>
        <translation>%1 : le courant %2 A est hors limites (-%3 à %3 A)</translation>
    </message>
    <message>
        <source>the computation gave a value that is not a finite number; nothing was written</source>
        <translation>le calcul a donné une valeur qui n&apos;est pas un nombre fini ; rien n&apos;a été écrit</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: %4 is out of range (at most 1e9 either way)</source>
        <translation>%1:%2:%3 : coefficients : %4 est hors limites (au plus 1e9 dans un sens ou l&apos;autre)</translation>
    </message>
    <message>
        <source>%1: %2 coefficients; a fit has at most 7 (degree 6)</source>
        <translation>%1 : %2 coefficients ; un ajustement en a au plus 7 (degré 6)</translation>
    </message>
    <message>
        <source>--mu &apos;%1&apos; is not a number above 0, up to 1e6</source>
        <translation>--mu &apos;%1&apos; n&apos;est pas un nombre au-dessus de 0, jusqu&apos;à 1e6</translation>
    </message>
    <message>
        <source>Plan: %1; %2 maneuvers (%3 pivots, %4 traversals); %5 of %6 cubes on the target (%7 %); %8 s processor time, %9 s wall clock (%10)</source>
        <translation>Plan : %1 ; %2 manœuvres (%3 pivots, %4 traversées) ; %5 cubes sur %6 à la cible (%7 %) ; %8 s de temps processeur, %9 s de temps réel (%10)</translation>
    </message>
    <message>
        <source>Shortened from %1 maneuvers, the first complete plan</source>
        <translation>Raccourci à partir de %1 manœuvres, le premier plan complet</translation>
    </message>
    <message>
        <source>short: the commands and -1; full: padded with -1 to the evaluator&apos;s 2 x cap + 1 entries (default short)</source>
        <translation>short : les commandes et -1 ; full : complété par des -1 jusqu&apos;aux 2 x plafond + 1 entrées de l&apos;évaluateur (short par défaut)</translation>
    </message>
    <message>
        <source>The whole budget in processor seconds, building the plan and shortening it (default 20; 240 with --spoc3)</source>
        <translation>Le budget total en secondes de processeur, construction et raccourcissement du plan (20 par défaut ; 240 avec --spoc3)</translation>
    </message>
    <message>
        <source>Seed of the planner&apos;s random choices (default 1); attempts still stop on processor time, so plans can differ a little between runs</source>
        <translation>Graine des choix aléatoires du planificateur (1 par défaut) ; les essais s&apos;arrêtent toujours sur le temps processeur, les plans peuvent donc varier un peu d&apos;une exécution à l&apos;autre</translation>
    </message>
    <message>
        <source>--seed &apos;%1&apos; is not a positive whole number</source>
        <translation>--seed &apos;%1&apos; n&apos;est pas un nombre entier positif</translation>
    </message>
    <message>
        <source>--chromosome-format &apos;%1&apos; is not short or full</source>
        <translation>--chromosome-format &apos;%1&apos; n&apos;est ni short ni full</translation>
    </message>
    <message>
        <source>--chromosome-format needs --chromosome</source>
        <translation>--chromosome-format nécessite --chromosome</translation>
    </message>
    <message>
        <source>the command cap of SpOC-3 problem &apos;%1&apos; is not known (no problem.json): give --cap N</source>
        <translation>le plafond de commandes du problème SpOC-3 &apos;%1&apos; n&apos;est pas connu (pas de problem.json) : indiquez --cap N</translation>
    </message>
    <message>
        <source>--from %1, --to %2</source>
        <translation>--from %1, --to %2</translation>
    </message>
    <message>
        <source>SpOC-3 %1: %2 of %3 commands, %4 of %5 cubes placed; %6 score %7, fitness %8</source>
        <translation>SpOC-3 %1 : %2 commandes sur %3, %4 cubes sur %5 placés ; score %6 %7, fitness %8</translation>
    </message>
    <message>
        <source>official</source>
        <translation>officiel</translation>
    </message>
    <message>
        <source>unofficial (no problem.json)</source>
        <translation>non officiel (pas de problem.json)</translation>
    </message>
    <message>
        <source>cannot draw the image %1</source>
        <translation>impossible de dessiner l&apos;image %1</translation>
    </message>
    <message>
        <source>The paper&apos;s cases on schedules of the paper&apos;s lengths (the paper&apos;s numbers: 1.53 s, 1.03 s, 1.13 s are its programmed schedules, not measured swings; the split into launch, travel and catch is core&apos;s default proportions, not the paper&apos;s). What the physics says of them:</source>
        <translation>Les cas de l&apos;article sur des séquences de la durée de l&apos;article (chiffres de l&apos;article : 1,53 s, 1,03 s, 1,13 s sont ses séquences programmées, pas des basculements mesurés ; la répartition en lancement, trajet et capture suit les proportions par défaut de core, pas celles de l&apos;article). Ce qu&apos;en dit la physique :</translation>
    </message>
    <message>
        <source>core: the paper&apos;s mu = 874 at every current</source>
        <translation>noyau : mu = 874 de l&apos;article à tout courant</translation>
    </message>
    <message>
        <source>core: physical model (demagnetized, saturating rod; nothing fitted)</source>
        <translation>noyau : modèle physique (barreau démagnétisé, saturant ; rien d&apos;ajusté)</translation>
    </message>
    <message>
        <source>swing: launch to the faces meeting; caught: launch to the catch bond; spare: schedule left after the catch; min launch / min travel: shortest phase that still catches (bisection, 1 ms), the others as scheduled.</source>
        <translation>bascule : du lancement à la rencontre des faces ; capturé : du lancement à la liaison de capture ; reste : séquence restante après la capture ; lancement / trajet min : phase la plus courte qui capture encore (bissection, 1 ms), les autres comme prévu.</translation>
    </message>
    <message>
        <source>%1 of %2 cases caught on the paper&apos;s schedules.</source>
        <translation>%1 cas sur %2 capturés avec les séquences de l&apos;article.</translation>
    </message>
    <message>
        <source>Launching pulse, s (default: the script&apos;s launch phase)</source>
        <translation>Impulsion de lancement, s (par défaut : la phase de lancement du script)</translation>
    </message>
    <message>
        <source>Integration step, s (default 0.0002)</source>
        <translation>Pas d&apos;intégration, s (par défaut 0,0002)</translation>
    </message>
    <message>
        <source>Force law: mu (the paper&apos;s mu = 874 at every current, default) or physical (saturating core)</source>
        <translation>Loi de force : mu (mu = 874 de l&apos;article à tout courant, par défaut) ou physical (noyau saturant)</translation>
    </message>
    <message>
        <source>--dt &apos;%1&apos; is not a step from 0.000001 to 0.005 s</source>
        <translation>--dt &apos;%1&apos; n&apos;est pas un pas de 0,000001 à 0,005 s</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu or physical</source>
        <translation>--core &apos;%1&apos; n&apos;est ni mu ni physical</translation>
    </message>
    <message>
        <source>%1 has %2 cubes; simulate handles at most %3</source>
        <translation>%1 a %2 cubes ; simulate en traite au plus %3</translation>
    </message>
    <message>
        <source>Streams a script&apos;s timed magnet commands to the EVMC transmitter over a serial port (or a pseudo-terminal such as evmc-txemu&apos;s). It waits for the transmitter to answer (a Nano resets when its port opens), uploads the schedule as the transmitter&apos;s queue allows, arms it and, with --trigger, starts it; otherwise the transmitter&apos;s button starts it. Ctrl-C aborts: every magnet off. When the link fails (no answer, damaged or lost bytes) it writes ABORT before closing the port. Exit code 0 when the schedule ran to its end, 3 when the link failed or the run was stopped (aborted, the transmitter&apos;s radio failed, or the transmitter stopped hearing the host).</source>
        <translation>Transmet les commandes d&apos;aimants programmées d&apos;un script à l&apos;émetteur EVMC par un port série (ou un pseudo-terminal comme celui d&apos;evmc-txemu). Il attend que l&apos;émetteur réponde (un Nano se réinitialise à l&apos;ouverture de son port), envoie le programme au rythme que permet la file de l&apos;émetteur, l&apos;arme et, avec --trigger, le démarre ; sinon le bouton de l&apos;émetteur le démarre. Ctrl-C interrompt : tous les aimants éteints. Si la liaison échoue (pas de réponse, octets endommagés ou perdus), ABORT est écrit avant de fermer le port. Code de sortie 0 si le programme est allé à son terme, 3 si la liaison a échoué ou si l&apos;exécution a été arrêtée (interrompue, radio de l&apos;émetteur en panne, ou l&apos;émetteur ne recevait plus l&apos;hôte).</translation>
    </message>
    <message>
        <source>wrote ABORT %1 times before closing the port (unconfirmed; without the host the transmitter stops a run by itself after 1 s)</source>
        <translation>ABORT écrit %1 fois avant de fermer le port (non confirmé ; sans l&apos;hôte, l&apos;émetteur arrête de lui-même une exécution après 1 s)</translation>
    </message>
    <message>
        <source>Link: %1 frames sent, %2 sent again (%3 reported damaged by the transmitter, %4 unanswered), %5 acks, %6 naks, %7 damaged answers received, last round trip %8 ms.</source>
        <translation>Liaison : %1 trames envoyées, %2 renvoyées (%3 signalées endommagées par l&apos;émetteur, %4 sans réponse), %5 ACK, %6 NAK, %7 réponses endommagées reçues, dernier aller-retour %8 ms.</translation>
    </message>
    <message>
        <source>cannot draw the plot &apos;%1&apos;</source>
        <translation>impossible de dessiner le graphique &apos;%1&apos;</translation>
    </message>
    <message>
        <source>current_A  mu(per-current LSQ)  mu(I) fit  physical core (equivalent mu at %1 mm)</source>
        <translation>current_A  mu(MC par courant)  mu(I) ajusté  noyau physique (mu équivalent à %1 mm)</translation>
    </message>
    <message>
        <source>Writes SYNTHETIC force measurements (not measured: the paper publishes none) for trying &apos;forces calibrate&apos;: the paper&apos;s two experiments, 5 trials each, from the saturating physical core model, with Gaussian noise.</source>
        <translation>Écrit des mesures de force SYNTHÉTIQUES (non mesurées : l&apos;article n&apos;en publie aucune) pour essayer &apos;forces calibrate&apos; : les deux expériences de l&apos;article, 5 essais chacune, d&apos;après le modèle physique du noyau qui sature, avec un bruit gaussien.</translation>
    </message>
    <message>
        <source>Force law: the calibrated mu(I) of a fit.json written by &apos;evmc forces calibrate&apos; (instead of --core)</source>
        <translation>Loi de force : le mu(I) calibré d&apos;un fit.json écrit par &apos;evmc forces calibrate&apos; (au lieu de --core)</translation>
    </message>
    <message>
        <source>give --core or --fit, not both</source>
        <translation>donner --core ou --fit, pas les deux</translation>
    </message>
    <message>
        <source>Lower bound: not computed (more than %1 cubes of one type to match)</source>
        <translation>Borne inférieure : non calculée (plus de %1 cubes d’un même type à apparier)</translation>
    </message>
    <message>
        <source>Lower bound: %1 maneuvers (each cube matched to a target cell, at least max(Linf, ceil(L1/2)) maneuvers each); the plan has %2 times that</source>
        <translation>Borne inférieure : %1 manœuvres (chaque cube apparié à une cellule cible, au moins max(Linf, ceil(L1/2)) manœuvres chacun) ; le plan en a %2 fois plus</translation>
    </message>
    <message>
        <source>Also report how many maneuvers could run in parallel, and a lower bound on the maneuvers</source>
        <translation>Indiquer aussi combien de manœuvres pourraient s’exécuter en parallèle, et une borne inférieure du nombre de manœuvres</translation>
    </message>
    <message>
        <source>Electromagnet forces: sweep, calibrate, convergence, phase-sweep, table, synthesize</source>
        <translation>Forces des électroaimants : sweep, calibrate, convergence, phase-sweep, table, synthesize</translation>
    </message>
    <message>
        <source>the paper&apos;s Ampere sum against where the second helix starts (0 to 360 degrees)</source>
        <translation>la somme d&apos;Ampère de l&apos;article en fonction du départ de la seconde hélice (0 à 360 degrés)</translation>
    </message>
    <message>
        <source>The paper&apos;s discretized Ampere sum at one gap as the start of coil 2&apos;s helix turns about its axis from 0 to 360 degrees, against the loop method (the converged reference, which does not depend on it). Both coils at --current, like polarities; force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>La somme d&apos;Ampère discrétisée de l&apos;article à un écart, quand le départ de l&apos;hélice de la bobine 2 tourne autour de son axe de 0 à 360 degrés, comparée à la méthode des boucles (la référence convergée, qui n&apos;en dépend pas). Les deux bobines à --current, polarités identiques ; force_N est le long de la ligne de la bobine 1 à la bobine 2 : positive, elle repousse.</translation>
    </message>
    <message>
        <source>Gap in mm (default 0.5)</source>
        <translation>Écart en mm (0.5 par défaut)</translation>
    </message>
    <message>
        <source>Ampere elements per turn (default 10, the paper&apos;s)</source>
        <translation>Éléments d&apos;Ampère par spire (10 par défaut, comme l&apos;article)</translation>
    </message>
    <message>
        <source>Steps from 0 to 360 degrees (default 36: every 10 degrees)</source>
        <translation>Pas de 0 à 360 degrés (36 par défaut : tous les 10 degrés)</translation>
    </message>
    <message>
        <source>Plot of force against the helix phase (.png or .pdf)</source>
        <translation>Graphique de la force en fonction de la phase de l&apos;hélice (.png ou .pdf)</translation>
    </message>
    <message>
        <source>--core physical has no Ampere sum (it always uses the loop method); give mu or air</source>
        <translation>--core physical n&apos;a pas de somme d&apos;Ampère (il utilise toujours la méthode des boucles) ; donnez mu ou air</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not a number of millimetres</source>
        <translation>--gap &apos;%1&apos; n&apos;est pas un nombre de millimètres</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a whole number of 3 to %2 (at most 2 million elements per coil of %3 turns)</source>
        <translation>--per-turn &apos;%1&apos; n&apos;est pas un entier de 3 à %2 (au plus 2 millions d&apos;éléments par bobine de %3 spires)</translation>
    </message>
    <message>
        <source>--steps &apos;%1&apos; is not a whole number of 2 to 3600</source>
        <translation>--steps &apos;%1&apos; n&apos;est pas un entier de 2 à 3600</translation>
    </message>
    <message>
        <source>the loop method&apos;s force is 0 at these settings: no percentage to give</source>
        <translation>la force de la méthode des boucles est nulle avec ces réglages : aucun pourcentage possible</translation>
    </message>
    <message>
        <source>%1 per turn (the paper&apos;s)</source>
        <translation>%1 par spire (comme l&apos;article)</translation>
    </message>
    <message>
        <source>%1 per turn</source>
        <translation>%1 par spire</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum, %1 (%2 elements per coil); %3, gap %4 mm, %5 A, core %6</source>
        <translation>La somme d&apos;Ampère de l&apos;article, %1 (%2 éléments par bobine) ; %3, écart %4 mm, %5 A, noyau %6</translation>
    </message>
    <message>
        <source>Loop method (the converged reference): %1 N</source>
        <translation>Méthode des boucles (la référence convergée) : %1 N</translation>
    </message>
    <message>
        <source>phase_deg    ampere_N   % of loops</source>
        <translation>phase_deg    ampere_N   % de loops</translation>
    </message>
    <message>
        <source>%1 % (at %2 degrees) to %3 % (at %4 degrees) of the loop method&apos;s force</source>
        <translation>%1 % (à %2 degrés) à %3 % (à %4 degrés) de la force de la méthode des boucles</translation>
    </message>
    <message>
        <source>Over %1 phases: %2; mean %3 %</source>
        <translation>Sur %1 phases : %2 ; moyenne %3 %</translation>
    </message>
    <message>
        <source>%1 Ampere sums in %2 s</source>
        <translation>%1 sommes d&apos;Ampère en %2 s</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against where coil 2&apos;s helix starts (%1, gap %2 mm, %3 A, core %4)</source>
        <translation>La somme d&apos;Ampère de l&apos;article selon le départ de l&apos;hélice de la bobine 2 (%1, écart %2 mm, %3 A, noyau %4)</translation>
    </message>
    <message>
        <source>start of coil 2&apos;s helix (degrees)</source>
        <translation>départ de l&apos;hélice de la bobine 2 (degrés)</translation>
    </message>
    <message>
        <source>Ampere sum, %1: %2 % to %3 %</source>
        <translation>Somme d&apos;Ampère, %1 : %2 % à %3 %</translation>
    </message>
    <message>
        <source>loop method (converged reference, 100 %)</source>
        <translation>méthode des boucles (référence convergée, 100 %)</translation>
    </message>
    <message>
        <source>core: the calibrated mu(I) of %1</source>
        <translation>noyau : le mu(I) étalonné de %1</translation>
    </message>
    <message>
        <source>Simulate the paper&apos;s cases on its schedules: swing, catch, time to spare, shortest phases (the paper&apos;s mu and the physical core; with --fit also the calibrated mu(I))</source>
        <translation>Simuler les cas de l&apos;article sur ses séquences : bascule, capture, temps restant, phases les plus courtes (le mu de l&apos;article et le noyau physique ; avec --fit aussi le mu(I) étalonné)</translation>
    </message>
    <message>
        <source>--current-scale %1 drives the magnets at %2 A; %3 is known up to %4 A only (beyond it the force would grow with I^2, as a saturating core does not)</source>
        <translation>--current-scale %1 alimente les aimants à %2 A ; %3 n&apos;est connu que jusqu&apos;à %4 A (au-delà la force croîtrait comme I^2, ce que ne fait pas un noyau qui sature)</translation>
    </message>
    <message>
        <source>the calibrated mu(I)</source>
        <translation>le mu(I) étalonné</translation>
    </message>
    <message>
        <source>the physical core</source>
        <translation>le noyau physique</translation>
    </message>
    <message>
        <source>case</source>
        <translation>cas</translation>
    </message>
    <message>
        <source>schedule s</source>
        <translation>séquence s</translation>
    </message>
    <message>
        <source>swing s</source>
        <translation>bascule s</translation>
    </message>
    <message>
        <source>caught s</source>
        <translation>capturé s</translation>
    </message>
    <message>
        <source>spare s</source>
        <translation>reste s</translation>
    </message>
    <message>
        <source>peak deg/s</source>
        <translation>pic deg/s</translation>
    </message>
    <message>
        <source>impact deg/s</source>
        <translation>impact deg/s</translation>
    </message>
    <message>
        <source>impact mm/s</source>
        <translation>impact mm/s</translation>
    </message>
    <message>
        <source>min launch s</source>
        <translation>lancement min s</translation>
    </message>
    <message>
        <source>min travel s</source>
        <translation>trajet min s</translation>
    </message>
    <message>
        <source>result</source>
        <translation>résultat</translation>
    </message>
    <message>
        <source>Of the difference: %1 maneuvers from which cube goes to which cell (the same bound from each cube&apos;s start to where the plan ends it: %2), %3 from the ways (the plan&apos;s maneuvers beyond that bound)</source>
        <translation>De l&apos;écart : %1 manœuvres dues au choix du cube qui va dans chaque cellule (la même borne du départ de chaque cube jusqu&apos;à l&apos;endroit où le plan le laisse : %2), %3 dues aux trajets (les manœuvres du plan au-delà de cette borne)</translation>
    </message>
</context>
<context>
    <name>evmc::app::link::Text</name>
    <message>
        <source>message slot %1 ms is outside %2..255 ms</source>
        <translation>le créneau de message de %1 ms est hors de %2..255 ms</translation>
    </message>
    <message>
        <source>step %1 starts after slot 65535 (%2 s at %3 ms per slot): the schedule is too long</source>
        <translation>l&apos;étape %1 commence après le créneau 65535 (%2 s à %3 ms par créneau) : la séquence est trop longue</translation>
    </message>
    <message>
        <source>step %1 of the script is illegal; only complete scripts are sent</source>
        <translation>l&apos;étape %1 du script est illégale ; seuls les scripts complets sont envoyés</translation>
    </message>
    <message>
        <source>cube IDs above 511 cannot be addressed by the 16-bit command: %1</source>
        <translation>les ID de cube supérieurs à 511 ne peuvent pas être adressés par la commande de 16 bits : %1</translation>
    </message>
    <message>
        <source>there is no step %1 (the script has %2)</source>
        <translation>il n&apos;y a pas d&apos;étape %1 (le script en a %2)</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>impossible d&apos;ouvrir %1 : %2</translation>
    </message>
    <message>
        <source>%1: DTR cannot be set (%2); carrying on without it</source>
        <translation>%1 : impossible de positionner DTR (%2) ; poursuite sans</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>the frame arrived damaged</source>
        <translation>la trame est arrivée endommagée</translation>
    </message>
    <message>
        <source>unknown message type</source>
        <translation>type de message inconnu</translation>
    </message>
    <message>
        <source>malformed payload</source>
        <translation>charge utile mal formée</translation>
    </message>
    <message>
        <source>not allowed in the transmitter&apos;s present state</source>
        <translation>non autorisé dans l&apos;état actuel de l&apos;émetteur</translation>
    </message>
    <message>
        <source>queue full</source>
        <translation>file d&apos;attente pleine</translation>
    </message>
    <message>
        <source>reason %1</source>
        <translation>motif %1</translation>
    </message>
    <message>
        <source>lost the port: %1</source>
        <translation>port perdu : %1</translation>
    </message>
    <message>
        <source>opened %1; waiting for the transmitter to answer</source>
        <translation>%1 ouvert ; en attente de la réponse de l&apos;émetteur</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>%1 fermé</translation>
    </message>
    <message>
        <source>the link was closed</source>
        <translation>la liaison a été fermée</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>erreur : %1</translation>
    </message>
    <message>
        <source>cannot write to %1: %2</source>
        <translation>impossible d&apos;écrire sur %1 : %2</translation>
    </message>
    <message>
        <source> (ahead of the queue)</source>
        <translation> (avant la file d&apos;attente)</translation>
    </message>
    <message>
        <source>a schedule is already running</source>
        <translation>une séquence est déjà en cours</translation>
    </message>
    <message>
        <source>the transmitter is not connected</source>
        <translation>l&apos;émetteur n&apos;est pas connecté</translation>
    </message>
    <message>
        <source>the schedule has no commands</source>
        <translation>la séquence ne contient aucune commande</translation>
    </message>
    <message>
        <source>damaged frame received (error %1), dropped</source>
        <translation>trame endommagée reçue (erreur %1), ignorée</translation>
    </message>
    <message>
        <source>transmitter answered after %1 ms</source>
        <translation>l&apos;émetteur a répondu après %1 ms</translation>
    </message>
    <message>
        <source>aborted: every magnet switched off</source>
        <translation>interrompu : tous les aimants éteints</translation>
    </message>
    <message>
        <source>the transmitter refused %1: %2</source>
        <translation>l&apos;émetteur a refusé %1 : %2</translation>
    </message>
    <message>
        <source>schedule completed: %1 commands in %2 slots</source>
        <translation>séquence terminée : %1 commandes dans %2 créneaux</translation>
    </message>
    <message>
        <source>%1 does not take data: %2 bytes waiting for %3 ms</source>
        <translation>%1 n&apos;accepte pas de données : %2 octets en attente depuis %3 ms</translation>
    </message>
    <message>
        <source>no answer from the transmitter on %1 within %2 s</source>
        <translation>aucune réponse de l&apos;émetteur sur %1 en %2 s</translation>
    </message>
    <message>
        <source>the transmitter does not answer (%1 sent %2 times, no reply)</source>
        <translation>l&apos;émetteur ne répond pas (%1 envoyé %2 fois, sans réponse)</translation>
    </message>
    <message>
        <source>%1 went away (unplugged, or its other end closed): %2</source>
        <translation>%1 a disparu (débranché, ou son autre extrémité a été fermée) : %2</translation>
    </message>
    <message>
        <source>cannot open %1: permission denied. Add your user to the group &apos;%2&apos; (sudo usermod -aG %2 $USER), then log out and in again</source>
        <translation>impossible d&apos;ouvrir %1 : permission refusée. Ajoutez votre utilisateur au groupe « %2 » (sudo usermod -aG %2 $USER), puis déconnectez-vous et reconnectez-vous</translation>
    </message>
    <message>
        <source>cannot open %1: %2 (is it open in another program, such as a serial monitor?)</source>
        <translation>impossible d&apos;ouvrir %1 : %2 (est-il ouvert dans un autre programme, comme un moniteur série ?)</translation>
    </message>
    <message>
        <source>its radio does not confirm its sends (radio fault)</source>
        <translation>sa radio ne confirme pas ses envois (défaut radio)</translation>
    </message>
    <message>
        <source>ABORT seq %1 written %2 times before letting go of the port (not waiting for its answer)</source>
        <translation>ABORT seq %1 écrit %2 fois avant de lâcher le port (sans attendre sa réponse)</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: the transmitter got it damaged (try %3)</source>
        <translation>%1 seq %2 renvoyé : l&apos;émetteur l&apos;a reçu endommagé (essai %3)</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: no answer (try %3)</source>
        <translation>%1 seq %2 renvoyé : pas de réponse (essai %3)</translation>
    </message>
    <message>
        <source>the line to the transmitter damages data: %1 was sent %2 times; the transmitter got %3 of the copies damaged, %4 damaged answers came back, and %5 copies had no answer at all (check the cable and the baud rate)</source>
        <translation>la ligne vers l&apos;émetteur endommage les données : %1 a été envoyé %2 fois ; l&apos;émetteur a reçu %3 des copies endommagées, %4 réponses endommagées sont revenues et %5 copies sont restées sans réponse (vérifiez le câble et le débit)</translation>
    </message>
    <message>
        <source>the transmitter&apos;s radio failed (a send was not confirmed) at slot %1: the run was stopped, %2 of %3 commands not sent; the cubes switch off by their watchdog</source>
        <translation>la radio de l&apos;émetteur a failli au créneau %1 (un envoi n&apos;a pas été confirmé) : l&apos;exécution a été arrêtée, %2 commandes sur %3 non envoyées ; les cubes s&apos;éteignent par leur chien de garde</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it was itself stalled for 1 s or more and could not hear the host; %2 of %3 commands not sent</source>
        <translation>l&apos;émetteur a arrêté l&apos;exécution au créneau %1 : il a lui-même été bloqué 1 s ou plus et ne pouvait pas entendre l&apos;hôte ; %2 commandes sur %3 non envoyées</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it stopped hearing the host; %2 of %3 commands not sent</source>
        <translation>l&apos;émetteur a arrêté l&apos;exécution au créneau %1 : il ne reçoit plus l&apos;hôte ; %2 commandes sur %3 non envoyées</translation>
    </message>
    <message>
        <source>the run was stopped at the transmitter (slot %1); %2 of %3 commands not sent</source>
        <translation>l&apos;exécution a été arrêtée à l&apos;émetteur (créneau %1) ; %2 commandes sur %3 non envoyées</translation>
    </message>
</context>
<context>
    <name>evmc::core</name>
    <message>
        <source>not valid JSON: %1</source>
        <translation>JSON non valide : %1</translation>
    </message>
    <message>
        <source>a project file holds a JSON object</source>
        <translation>un fichier de projet contient un objet JSON</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;evmc-project&quot;</source>
        <translation>&quot;format&quot; doit valoir &quot;evmc-project&quot;</translation>
    </message>
    <message>
        <source>unsupported project version (this evmc reads version %1)</source>
        <translation>version de projet non prise en charge (cet evmc lit la version %1)</translation>
    </message>
    <message>
        <source>unknown field &quot;%1&quot; (expected one of: %2)</source>
        <translation>champ inconnu &quot;%1&quot; (attendu l&apos;un de : %2)</translation>
    </message>
    <message>
        <source>missing the &quot;script&quot; object</source>
        <translation>l&apos;objet &quot;script&quot; manque</translation>
    </message>
    <message>
        <source>missing the &quot;configuration&quot; object</source>
        <translation>l&apos;objet &quot;configuration&quot; manque</translation>
    </message>
    <message>
        <source>next_step must be a whole number in 0..%1</source>
        <translation>next_step doit être un entier dans 0..%1</translation>
    </message>
    <message>
        <source>cannot open the file</source>
        <translation>impossible d&apos;ouvrir le fichier</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>il n&apos;y a pas de cube %1</translation>
    </message>
    <message>
        <source>the named pivot cube %1 does not exist</source>
        <translation>le cube pivot %1 indiqué n&apos;existe pas</translation>
    </message>
    <message>
        <source>cube %1 is not a face neighbour of cube %2 in the plane perpendicular to %3</source>
        <translation>le cube %1 n&apos;est pas voisin par une face du cube %2 dans le plan perpendiculaire à %3</translation>
    </message>
    <message>
        <source>cube %1 has no face neighbour in the plane perpendicular to %2 to pivot on</source>
        <translation>le cube %1 n&apos;a aucun voisin par une face dans le plan perpendiculaire à %2 autour duquel pivoter</translation>
    </message>
    <message>
        <source>the path of cube %1 about cube %2 is obstructed by %3</source>
        <translation>la trajectoire du cube %1 autour du cube %2 est obstruée par %3</translation>
    </message>
    <message>
        <source>moving cube %1 would split the structure: the other cubes would lose face contact</source>
        <translation>déplacer le cube %1 scinderait la structure : les autres cubes perdraient le contact par les faces</translation>
    </message>
    <message>
        <source>the start configuration has no cubes</source>
        <translation>la configuration de départ ne contient aucun cube</translation>
    </message>
    <message>
        <source>the start has %1 cubes but the target %2 cells</source>
        <translation>le départ compte %1 cubes mais la cible %2 cellules</translation>
    </message>
    <message>
        <source>the start configuration is not face-connected</source>
        <translation>la configuration de départ n&apos;est pas reliée par les faces</translation>
    </message>
    <message>
        <source>the target lists cell %1 twice</source>
        <translation>la cible liste la cellule %1 deux fois</translation>
    </message>
    <message>
        <source>the target shape is not face-connected</source>
        <translation>la forme cible n&apos;est pas reliée par les faces</translation>
    </message>
    <message>
        <source>cube type %1: the start has %2 more cubes than the target has cells</source>
        <translation>type de cube %1 : le départ a %2 cubes de plus que la cible n&apos;a de cellules</translation>
    </message>
    <message>
        <source>no legal way on was found with %1 of %2 cubes in place</source>
        <translation>aucune suite légale trouvée, avec %1 cubes sur %2 en place</translation>
    </message>
    <message>
        <source>the configuration has no cubes</source>
        <translation>la configuration ne contient aucun cube</translation>
    </message>
    <message>
        <source>cube ID %1 is out of range (1..%2)</source>
        <translation>l&apos;ID de cube %1 est hors limites (1..%2)</translation>
    </message>
    <message>
        <source>cell %1 of cube %2 is out of range (coordinates within +-%3)</source>
        <translation>la cellule %1 du cube %2 est hors limites (coordonnées dans +-%3)</translation>
    </message>
    <message>
        <source>duplicate cube ID %1 (first used at line %2)</source>
        <translation>ID de cube %1 en double (utilisé d&apos;abord à la ligne %2)</translation>
    </message>
    <message>
        <source>cube %1 is in cell %2, which cube %3 already occupies</source>
        <translation>le cube %1 est dans la cellule %2, déjà occupée par le cube %3</translation>
    </message>
    <message>
        <source>the shape is not face-connected: cubes %1 touch no face of the largest group (%2 cubes)</source>
        <translation>la forme n&apos;est pas reliée par les faces : les cubes %1 ne touchent aucune face du plus grand groupe (%2 cubes)</translation>
    </message>
    <message>
        <source>field &quot;%1&quot; is given twice</source>
        <translation>le champ &quot;%1&quot; est indiqué deux fois</translation>
    </message>
    <message>
        <source>further errors not shown: %1</source>
        <translation>autres erreurs non affichées : %1</translation>
    </message>
    <message>
        <source>expected a %1, found a %2</source>
        <translation>%1 attendu, %2 trouvé</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>entier attendu, %1 trouvé</translation>
    </message>
    <message>
        <source>%1 is out of range (%2..%3)</source>
        <translation>%1 est hors limites (%2..%3)</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>nombre attendu, %1 trouvé</translation>
    </message>
    <message>
        <source>unknown format &quot;%1&quot; (expected &quot;evmc-script&quot; or &quot;evmc-shape&quot;)</source>
        <translation>format inconnu &quot;%1&quot; (&quot;evmc-script&quot; ou &quot;evmc-shape&quot; attendu)</translation>
    </message>
    <message>
        <source>missing field &quot;%1&quot;</source>
        <translation>champ &quot;%1&quot; manquant</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (%2)</source>
        <translation>la version de format %1 est plus récente que celle que lit ce programme (%2)</translation>
    </message>
    <message>
        <source>expected [x, y, z] with three whole numbers</source>
        <translation>[x, y, z] attendu avec trois entiers</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a rotation of the cube (write the world directions of body X, Y and Z, e.g. &quot;+X+Y+Z&quot; or &quot;+Y-X+Z&quot;)</source>
        <translation>&quot;%1&quot; n&apos;est pas une rotation du cube (écrivez les directions dans le repère monde des axes X, Y et Z du corps, par ex. &quot;+X+Y+Z&quot; ou &quot;+Y-X+Z&quot;)</translation>
    </message>
    <message>
        <source>a shape file holds no maneuvers (use &quot;format&quot;: &quot;evmc-script&quot;)</source>
        <translation>un fichier de forme ne contient pas de manœuvres (utilisez &quot;format&quot;: &quot;evmc-script&quot;)</translation>
    </message>
    <message>
        <source>there is no cube %1 in the configuration</source>
        <translation>il n&apos;y a pas de cube %1 dans la configuration</translation>
    </message>
    <message>
        <source>axis &quot;%1&quot; is not X, Y or Z</source>
        <translation>l&apos;axe &quot;%1&quot; n&apos;est pas X, Y ou Z</translation>
    </message>
    <message>
        <source>direction &quot;%1&quot; is not CW or CCW</source>
        <translation>la direction &quot;%1&quot; n&apos;est pas CW ou CCW</translation>
    </message>
    <message>
        <source>unknown CSV header &quot;%1&quot; (expected &quot;index,x,y,z,type&quot; or &quot;x,y,z[,r,g,b,alpha]&quot;)</source>
        <translation>en-tête CSV inconnu &quot;%1&quot; (&quot;index,x,y,z,type&quot; ou &quot;x,y,z[,r,g,b,alpha]&quot; attendu)</translation>
    </message>
    <message>
        <source>expected 5 fields (index,x,y,z,type), found %1</source>
        <translation>5 champs attendus (index,x,y,z,type), %1 trouvés</translation>
    </message>
    <message>
        <source>expected 3, 6 or 7 fields (x,y,z[,r,g,b,alpha]), found %1</source>
        <translation>3, 6 ou 7 champs attendus (x,y,z[,r,g,b,alpha]), %1 trouvés</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number within +-%2</source>
        <translation>&quot;%1&quot; n&apos;est pas un entier dans +-%2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube index (0..%2)</source>
        <translation>&quot;%1&quot; n&apos;est pas un index de cube (0..%2)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube type (0..1000)</source>
        <translation>&quot;%1&quot; n&apos;est pas un type de cube (0..1000)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>cube %1 did not reach its destination: it turned at most %2 of %3 degrees</source>
        <translation>le cube %1 n&apos;a pas atteint sa destination : il a tourné d&apos;au plus %2 degrés sur %3</translation>
    </message>
    <message>
        <source>cube %1 reached its destination but was not caught: it arrived at %2 deg/s and rebounded</source>
        <translation>le cube %1 a atteint sa destination mais n&apos;a pas été capturé : il est arrivé à %2 deg/s et a rebondi</translation>
    </message>
    <message>
        <source>the hinge between cubes %1 and %2 opened: the magnets could not hold it</source>
        <translation>la charnière entre les cubes %1 et %2 s&apos;est ouverte : les aimants n&apos;ont pas pu la maintenir</translation>
    </message>
    <message>
        <source>cube %1 collided with cube %2</source>
        <translation>le cube %1 est entré en collision avec le cube %2</translation>
    </message>
    <message>
        <source>no force model is available for the physics preview</source>
        <translation>aucun modèle de force n&apos;est disponible pour l&apos;aperçu physique</translation>
    </message>
    <message>
        <source>step %1 does not exist: the script has %2 step(s)</source>
        <translation>l&apos;étape %1 n&apos;existe pas : le script a %2 étape(s)</translation>
    </message>
    <message>
        <source>step %1 cannot run: step %2 is illegal (%3)</source>
        <translation>l&apos;étape %1 ne peut pas s&apos;exécuter : l&apos;étape %2 est illégale (%3)</translation>
    </message>
    <message>
        <source>step %1: %2</source>
        <translation>étape %1 : %2</translation>
    </message>
    <message>
        <source>step %1 is illegal: %2</source>
        <translation>l&apos;étape %1 est illégale : %2</translation>
    </message>
    <message>
        <source>coil %1 must be positive (got %2 mm)</source>
        <translation>le paramètre de bobine %1 doit être positif (reçu : %2 mm)</translation>
    </message>
    <message>
        <source>coil turns must be a positive whole number (got %1)</source>
        <translation>le nombre de spires de la bobine doit être un entier positif (reçu : %1)</translation>
    </message>
    <message>
        <source>coil layers must be a positive whole number (got %1)</source>
        <translation>le nombre de couches de la bobine doit être un entier positif (reçu : %1)</translation>
    </message>
    <message>
        <source>coil has more layers (%1) than turns (%2)</source>
        <translation>la bobine a plus de couches (%1) que de spires (%2)</translation>
    </message>
    <message>
        <source>wire gauge %1 AWG is outside 0..56</source>
        <translation>le calibre de fil %1 AWG est hors de 0..56</translation>
    </message>
    <message>
        <source>wire outer diameter %1 mm is smaller than its copper diameter %2 mm</source>
        <translation>le diamètre extérieur du fil %1 mm est inférieur à son diamètre de cuivre %2 mm</translation>
    </message>
    <message>
        <source>coil current is not a number</source>
        <translation>le courant de la bobine n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>core initial permeability must be at least 1 (got %1)</source>
        <translation>la perméabilité initiale du noyau doit être au moins 1 (reçu : %1)</translation>
    </message>
    <message>
        <source>core saturation flux density must be positive (got %1 T)</source>
        <translation>l&apos;induction de saturation du noyau doit être positive (reçu : %1 T)</translation>
    </message>
    <message>
        <source>effective permeability must be positive (got %1)</source>
        <translation>la perméabilité effective doit être positive (reçu : %1)</translation>
    </message>
    <message>
        <source>measured resistance and inductance cannot be negative</source>
        <translation>la résistance et l&apos;inductance mesurées ne peuvent pas être négatives</translation>
    </message>
    <message>
        <source>%1 turns per layer at a pitch of %2 mm need %3 mm, more than the winding length %4 mm</source>
        <translation>%1 spires par couche à un pas de %2 mm nécessitent %3 mm, plus que la longueur d&apos;enroulement %4 mm</translation>
    </message>
    <message>
        <source>the pitch %1 mm is finer than the wire (%2 mm): %3 layer(s) model a winding that needs about %4</source>
        <translation>le pas de %1 mm est plus fin que le fil (%2 mm) : %3 couche(s) modélisent un enroulement qui nécessite environ %4</translation>
    </message>
    <message>
        <source>a coil file holds one JSON object</source>
        <translation>un fichier de bobine contient un objet JSON</translation>
    </message>
    <message>
        <source>unknown key (see docs/forces.md for the coil file keys)</source>
        <translation>clé inconnue (voir docs/forces.md pour les clés du fichier de bobine)</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>entier attendu</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>nombre attendu</translation>
    </message>
    <message>
        <source>%1 elements are too few for a coil of %2 layer(s)</source>
        <translation>%1 éléments, c&apos;est trop peu pour une bobine de %2 couche(s)</translation>
    </message>
    <message>
        <source>the loop filament needs a whole number (3 or more) of elements per turn: %1 elements for %2 turns</source>
        <translation>le filament en boucles nécessite un nombre entier (3 ou plus) d&apos;éléments par spire : %1 éléments pour %2 spires</translation>
    </message>
    <message>
        <source>unknown arrangement &apos;%1&apos;</source>
        <translation>disposition inconnue &apos;%1&apos;</translation>
    </message>
    <message>
        <source>not an evmc force table (no &apos;# evmc force table 1&apos; line)</source>
        <translation>pas une table de forces evmc (pas de ligne &apos;# evmc force table 1&apos;)</translation>
    </message>
    <message>
        <source>expected the column line gap_m,current_A,fx_N,fy_N,fz_N</source>
        <translation>ligne de colonnes gap_m,current_A,fx_N,fy_N,fz_N attendue</translation>
    </message>
    <message>
        <source>expected five numbers</source>
        <translation>cinq nombres attendus</translation>
    </message>
    <message>
        <source>the rows do not form a grid of at least 2 gaps, gap-major with ascending currents</source>
        <translation>les lignes ne forment pas une grille d&apos;au moins 2 écarts, ordonnée par écart avec des courants croissants</translation>
    </message>
    <message>
        <source>coil 1: %1</source>
        <translation>bobine 1 : %1</translation>
    </message>
    <message>
        <source>coil 2: %1</source>
        <translation>bobine 2 : %1</translation>
    </message>
    <message>
        <source>the gap between the coils must be positive (got %1 mm)</source>
        <translation>l&apos;écart entre les bobines doit être positif (reçu : %1 mm)</translation>
    </message>
    <message>
        <source>coil %1&apos;s axis and reference must be perpendicular unit vectors</source>
        <translation>l&apos;axe et la référence de la bobine %1 doivent être des vecteurs unitaires perpendiculaires</translation>
    </message>
    <message>
        <source>the coils overlap: their windings interpenetrate by %1 mm</source>
        <translation>les bobines se chevauchent : leurs enroulements s&apos;interpénètrent de %1 mm</translation>
    </message>
    <message>
        <source>the header has no column &apos;%1&apos; (need current_A, gap_mm, force_N, trial)</source>
        <translation>l&apos;en-tête n&apos;a pas de colonne &apos;%1&apos; (requises : current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>%1 fields where the header has %2</source>
        <translation>%1 champs alors que l&apos;en-tête en a %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>a current cannot be negative here (got %1 A)</source>
        <translation>un courant ne peut pas être négatif ici (reçu : %1 A)</translation>
    </message>
    <message>
        <source>the gap must be positive (got %1 mm)</source>
        <translation>l&apos;écart doit être positif (reçu : %1 mm)</translation>
    </message>
    <message>
        <source>the trial must be a whole number (got %1)</source>
        <translation>l&apos;essai doit être un entier (reçu : %1)</translation>
    </message>
    <message>
        <source>the uncertainty must be a positive number of newtons, at most %2 (got &apos;%1&apos;)</source>
        <translation>l&apos;incertitude doit être un nombre positif de newtons, au plus %2 (reçu : &apos;%1&apos;)</translation>
    </message>
    <message>
        <source>no header line (current_A, gap_mm, force_N, trial)</source>
        <translation>pas de ligne d&apos;en-tête (current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>no measurement rows</source>
        <translation>aucune ligne de mesure</translation>
    </message>
    <message>
        <source>the degree of mu(I) must be 0..6 (got %1)</source>
        <translation>le degré de mu(I) doit être dans 0..6 (reçu : %1)</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>true ou false attendu</translation>
    </message>
    <message>
        <source>Launch</source>
        <translation>Lancement</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Trajet</translation>
    </message>
    <message>
        <source>Catch</source>
        <translation>Capture</translation>
    </message>
    <message>
        <source>caught</source>
        <translation>capturé</translation>
    </message>
    <message>
        <source>did not reach</source>
        <translation>non atteint</translation>
    </message>
    <message>
        <source>overshot</source>
        <translation>dépassé</translation>
    </message>
    <message>
        <source>hinge opened</source>
        <translation>charnière ouverte</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>collision</translation>
    </message>
    <message>
        <source>not simulated</source>
        <translation>non simulé</translation>
    </message>
    <message>
        <source>the planner ran out of memory</source>
        <translation>le planificateur a manqué de mémoire</translation>
    </message>
    <message>
        <source>placing the target anywhere compares every cube with every target cell: %1 cubes are more than the %2 it takes (place the target yourself)</source>
        <translation>placer la cible n&apos;importe où compare chaque cube à chaque cellule cible : %1 cubes dépassent les %2 que cela admet (placez la cible vous-même)</translation>
    </message>
    <message>
        <source>the start and the target span %1 x %2 x %3 cells, and the planner&apos;s grid over that box would have %4 cells, more than its limit of %5 (place the target nearer the start, or anywhere)</source>
        <translation>le départ et la cible couvrent %1 x %2 x %3 cellules, et la grille du planificateur sur ce pavé aurait %4 cellules, plus que sa limite de %5 (placez la cible plus près du départ, ou n&apos;importe où)</translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation>pas un objet JSON : %1</translation>
    </message>
    <message>
        <source>expected a whole number of at least %1</source>
        <translation>nombre entier d&apos;au moins %1 attendu</translation>
    </message>
    <message>
        <source>says %1 cubes, but initial.csv has %2</source>
        <translation>indique %1 cubes, mais initial.csv en a %2</translation>
    </message>
    <message>
        <source>says %1 cube types, but initial.csv has %2</source>
        <translation>indique %1 types de cubes, mais initial.csv en a %2</translation>
    </message>
    <message>
        <source>expected a number from 0 to below 1</source>
        <translation>nombre de 0 à moins de 1 attendu</translation>
    </message>
    <message>
        <source>cannot write the file: no space left on the device (the old file is unchanged)</source>
        <translation>impossible d&apos;écrire le fichier : plus de place sur le périphérique (l&apos;ancien fichier est inchangé)</translation>
    </message>
    <message>
        <source>cannot write the file: the file system is read-only</source>
        <translation>impossible d&apos;écrire le fichier : le système de fichiers est en lecture seule</translation>
    </message>
    <message>
        <source>cannot write the file: permission denied</source>
        <translation>impossible d&apos;écrire le fichier : permission refusée</translation>
    </message>
    <message>
        <source>cannot write the file: its folder does not exist</source>
        <translation>impossible d&apos;écrire le fichier : son dossier n&apos;existe pas</translation>
    </message>
    <message>
        <source>cannot write the file: it is a folder</source>
        <translation>impossible d&apos;écrire le fichier : c&apos;est un dossier</translation>
    </message>
    <message>
        <source>cannot write the file: too large for the file system (the old file is unchanged)</source>
        <translation>impossible d&apos;écrire le fichier : trop grand pour le système de fichiers (l&apos;ancien fichier est inchangé)</translation>
    </message>
    <message>
        <source>cannot write the file: %1 (the old file is unchanged)</source>
        <translation>impossible d&apos;écrire le fichier : %1 (l&apos;ancien fichier est inchangé)</translation>
    </message>
    <message>
        <source>a gap, current or force is out of range (gap above 0 up to %1 m, |current| up to %2 A, |force| up to %3 N)</source>
        <translation>un écart, un courant ou une force est hors limites (écart au-dessus de 0 jusqu&apos;à %1 m, |courant| jusqu&apos;à %2 A, |force| jusqu&apos;à %3 N)</translation>
    </message>
    <message>
        <source>the axis_offset_m or direction line is out of range (an offset under 1 m, a unit direction)</source>
        <translation>la ligne axis_offset_m ou direction est hors limites (un décalage inférieur à 1 m, une direction unitaire)</translation>
    </message>
    <message>
        <source>the current %1 A is out of range (0 to %2 A)</source>
        <translation>le courant %1 A est hors limites (0 à %2 A)</translation>
    </message>
    <message>
        <source>the gap %1 mm is out of range (above 0, up to %2 mm)</source>
        <translation>l&apos;écart %1 mm est hors limites (au-dessus de 0, jusqu&apos;à %2 mm)</translation>
    </message>
    <message>
        <source>the force %1 N is out of range (at most %2 N either way)</source>
        <translation>la force %1 N est hors limites (au plus %2 N dans un sens ou l&apos;autre)</translation>
    </message>
    <message>
        <source>launch</source>
        <translation>lancement</translation>
    </message>
    <message>
        <source>hinge</source>
        <translation>charnière</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>maintien</translation>
    </message>
    <message>
        <source>catch</source>
        <translation>capture</translation>
    </message>
    <message>
        <source>the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB</source>
        <translation>le fichier fait %1 Mio ; evmc lit les fichiers de script, de forme et de projet jusqu&apos;à %2 Mio</translation>
    </message>
    <message>
        <source>the air table turns cubes about Z only; cube %1 turns about %2</source>
        <translation>la table à air ne fait tourner les cubes qu&apos;autour de Z ; le cube %1 tourne autour de %2</translation>
    </message>
    <message>
        <source>the air table holds one layer of cubes; cube %1 is at z = %2, cube %3 at z = %4</source>
        <translation>la table à air porte une seule couche de cubes ; le cube %1 est à z = %2, le cube %3 à z = %4</translation>
    </message>
    <message>
        <source>the 2-link pendulum model takes two cubes; this lattice has %1</source>
        <translation>le modèle de pendule à 2 segments prend deux cubes ; ce réseau en a %1</translation>
    </message>
    <message>
        <source>the point-mass pendulum is singular at %1 s (its links come into line); use rigid cubes</source>
        <translation>le pendule à masses ponctuelles est singulier à %1 s (ses segments s&apos;alignent) ; utiliser des cubes rigides</translation>
    </message>
    <message>
        <source>a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3</source>
        <translation>un mu(I) de degré %1 demande au moins %2 courants non nuls différents ; les données en ont %3</translation>
    </message>
    <message>
        <source>air-table pivot</source>
        <translation>pivot sur table à air</translation>
    </message>
    <message>
        <source>air-table traversal</source>
        <translation>traversée sur table à air</translation>
    </message>
    <message>
        <source>microgravity pivot</source>
        <translation>pivot en microgravité</translation>
    </message>
    <message>
        <source>microgravity</source>
        <translation>microgravité</translation>
    </message>
    <message>
        <source>airtable</source>
        <translation>table à air</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>gravité</translation>
    </message>
    <message>
        <source>pivot</source>
        <translation>pivot</translation>
    </message>
    <message>
        <source>traversal</source>
        <translation>traversée</translation>
    </message>
</context>
</TS>
