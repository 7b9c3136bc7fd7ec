<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>evmc::app::BuiltIn</name>
    <message>
        <source>Four-cube demo</source>
        <translation>4 キューブのデモ</translation>
    </message>
    <message>
        <source>Four cubes in a row: cube 4 pivots onto cube 3, traverses over cubes 2 and 1, pivots down at the far end; then cube 3 pivots out of the plane about Y.</source>
        <translation>一列に並んだ 4 つのキューブ：キューブ 4 がキューブ 3 の上へピボットし、キューブ 2 と 1 の上をトラバースして、反対の端で下へピボットします。その後キューブ 3 が Y 軸まわりに平面の外へピボットします。</translation>
    </message>
    <message>
        <source>Pivot primitive</source>
        <translation>ピボットの基本動作</translation>
    </message>
    <message>
        <source>The paper&apos;s pivot: cube 2 swings 180 degrees about its shared edge with cube 1 and lands on top of it.</source>
        <translation>論文のピボット：キューブ 2 がキューブ 1 との共有エッジまわりに 180 度回転し、その上に着地します。</translation>
    </message>
    <message>
        <source>Traversal primitive</source>
        <translation>トラバースの基本動作</translation>
    </message>
    <message>
        <source>The paper&apos;s traversal: cube 3 turns 90 degrees from the face of cube 1 onto the face of cube 2.</source>
        <translation>論文のトラバース：キューブ 3 がキューブ 1 の面からキューブ 2 の面へ 90 度回転します。</translation>
    </message>
    <message>
        <source>chair to table</source>
        <translation>椅子からテーブルへ</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 9 maneuvers, reached.</source>
        <translation>evmc plan で計画：9 マニューバ、到達。</translation>
    </message>
    <message>
        <source>table to couch</source>
        <translation>テーブルからソファへ</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 31 maneuvers, reached.</source>
        <translation>evmc plan で計画：31 マニューバ、到達。</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>椅子</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube chair: 3x3 seat at y=1, back at y=2..3 along z=0, four legs at y=0 (y is up).</source>
        <translation>論文の 19 キューブの椅子：座面 3x3 は y=1、背もたれは z=0 に沿って y=2..3、脚 4 本は y=0（y が上）。</translation>
    </message>
    <message>
        <source>Couch</source>
        <translation>ソファ</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube couch: 5x2 seat at y=1, back at y=2 along z=0, four legs at y=0 (y is up).</source>
        <translation>論文の 19 キューブのソファ：座面 5x2 は y=1、背もたれは z=0 に沿って y=2、脚 4 本は y=0（y が上）。</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>テーブル</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube table: 3x3 top at y=1, two rails at y=0 (z=0 and z=2), four legs at y=-1 (y is up).</source>
        <translation>論文の 19 キューブのテーブル：天板 3x3 は y=1、2 本の横木は y=0（z=0 と z=2）、脚 4 本は y=-1（y が上）。</translation>
    </message>
</context>
<context>
    <name>evmc::app::Document</name>
    <message>
        <source>cell %1 is already occupied</source>
        <translation>セル %1 はすでに使われています</translation>
    </message>
    <message>
        <source>cell %1 touches no cube face</source>
        <translation>セル %1 はどのキューブの面にも接していません</translation>
    </message>
    <message>
        <source>cell %1 cannot take a cube</source>
        <translation>セル %1 にはキューブを置けません</translation>
    </message>
    <message>
        <source>Add cube %1</source>
        <translation>キューブ %1 を追加</translation>
    </message>
    <message>
        <source>nothing is selected</source>
        <translation>何も選択されていません</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>キューブ %1 は存在しません</translation>
    </message>
    <message>
        <source>removing these cubes would split the structure</source>
        <translation>これらのキューブを削除すると構造が分断されます</translation>
    </message>
    <message>
        <source>Remove cube %1</source>
        <translation>キューブ %1 を削除</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cube(s)</source>
        <translation>
            <numerusform>%n 個のキューブを削除</numerusform>
        </translation>
    </message>
    <message>
        <source>cell %1 is occupied</source>
        <translation>セル %1 は使われています</translation>
    </message>
    <message>
        <source>the moved cubes would not be face-connected to the rest</source>
        <translation>移動したキューブが残りと面でつながらなくなります</translation>
    </message>
    <message numerus="yes">
        <source>Move %n cube(s)</source>
        <translation>
            <numerusform>%n 個のキューブを移動</numerusform>
        </translation>
    </message>
    <message>
        <source>pivot of cube %1</source>
        <translation>キューブ %1 のピボット</translation>
    </message>
    <message>
        <source>traversal of cube %1</source>
        <translation>キューブ %1 のトラバース</translation>
    </message>
    <message>
        <source>maneuver of cube %1</source>
        <translation>キューブ %1 のマニューバ</translation>
    </message>
    <message>
        <source>The saved configuration is not the one the script leads to at step %1; the script&apos;s is shown.</source>
        <translation>保存された構成はステップ %1 でスクリプトが導く構成と異なります。スクリプトの構成を表示します。</translation>
    </message>
    <message>
        <source>Append %1</source>
        <translation>%1 を追加</translation>
    </message>
    <message>
        <source>Insert %1 as step %2</source>
        <translation>%1 をステップ %2 として挿入</translation>
    </message>
    <message>
        <source>there is no step %1</source>
        <translation>ステップ %1 はありません</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>ステップが選択されていません</translation>
    </message>
    <message>
        <source>Delete step %1</source>
        <translation>ステップ %1 を削除</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n steps</source>
        <translation>
            <numerusform>%n 個のステップを削除</numerusform>
        </translation>
    </message>
    <message>
        <source>Duplicate step %1</source>
        <translation>ステップ %1 を複製</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n steps</source>
        <translation>
            <numerusform>%n 個のステップを複製</numerusform>
        </translation>
    </message>
    <message>
        <source>steps move one place at a time</source>
        <translation>ステップは一度に 1 つずつ移動します</translation>
    </message>
    <message>
        <source>step %1 is already the first</source>
        <translation>ステップ %1 はすでに先頭です</translation>
    </message>
    <message>
        <source>step %1 is already the last</source>
        <translation>ステップ %1 はすでに最後です</translation>
    </message>
    <message>
        <source>Move step %1 up</source>
        <translation>ステップ %1 を上へ</translation>
    </message>
    <message>
        <source>Move step %1 down</source>
        <translation>ステップ %1 を下へ</translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps up</source>
        <translation>
            <numerusform>%n 個のステップを上へ</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps down</source>
        <translation>
            <numerusform>%n 個のステップを下へ</numerusform>
        </translation>
    </message>
    <message>
        <source>step %1 is already there</source>
        <translation>ステップ %1 はすでにそこにあります</translation>
    </message>
    <message>
        <source>Move step %1 to %2</source>
        <translation>ステップ %1 を %2 へ移動</translation>
    </message>
    <message>
        <source>the new order does not hold every step once</source>
        <translation>新しい順序にすべてのステップが 1 回ずつ含まれていません</translation>
    </message>
    <message>
        <source>nothing changed</source>
        <translation>変更はありません</translation>
    </message>
    <message numerus="yes">
        <source>Reorder %n steps</source>
        <translation>
            <numerusform>%n 個のステップを並べ替え</numerusform>
        </translation>
    </message>
    <message>
        <source>a wait lasts 0 to 3600 s</source>
        <translation>待ち時間は 0～3600 s です</translation>
    </message>
    <message>
        <source>a phase lasts 0 to 60 s</source>
        <translation>フェーズは 0～60 s です</translation>
    </message>
    <message>
        <source>the PWM duty is 0 to 255</source>
        <translation>PWM デューティは 0～255 です</translation>
    </message>
    <message>
        <source>Edit step %1</source>
        <translation>ステップ %1 を編集</translation>
    </message>
    <message>
        <source>a wait goes before a step: select one</source>
        <translation>待ち時間はステップの前に入ります。ステップを選択してください</translation>
    </message>
    <message>
        <source>a wait must last longer than 0 s</source>
        <translation>待ち時間は 0 s より長くなければなりません</translation>
    </message>
    <message>
        <source>Wait %1 s before step %2</source>
        <translation>ステップ %2 の前に %1 s 待つ</translation>
    </message>
    <message>
        <source>the start configuration is edited before step 1 only (the view shows the configuration before step %1): go to the start, or make this configuration the new start (Script menu)</source>
        <translation>開始構成はステップ 1 の前でのみ編集できます（表示はステップ %1 の前の構成です）。開始に戻るか、この構成を新しい開始にしてください（スクリプトメニュー）</translation>
    </message>
    <message>
        <source>the last cube stays</source>
        <translation>最後のキューブは残ります</translation>
    </message>
    <message>
        <source>the configuration shown is already the start</source>
        <translation>表示中の構成はすでに開始構成です</translation>
    </message>
    <message>
        <source>Make the configuration before step %1 the start</source>
        <translation>ステップ %1 の前の構成を開始にする</translation>
    </message>
</context>
<context>
    <name>evmc::app::ForcesDock</name>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>実測の平均 ± 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>実測（生データ）</translation>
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
        <translation>多項式 mu(I) = c0 + c1 I + ... の次数</translation>
    </message>
    <message>
        <source>Load measured CSV...</source>
        <translation>実測 CSV を読み込む...</translation>
    </message>
    <message>
        <source>Calibrate mu(I)</source>
        <translation>mu(I) を較正</translation>
    </message>
    <message>
        <source>Least-squares fit of mu(I) to the loaded measurements</source>
        <translation>読み込んだ実測値への mu(I) の最小二乗フィット</translation>
    </message>
    <message>
        <source>Export plot...</source>
        <translation>グラフをエクスポート...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV をエクスポート...</translation>
    </message>
    <message>
        <source>gap between windings (mm)</source>
        <translation>巻線間のギャップ (mm)</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>電流 (A)</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>力 (mN)</translation>
    </message>
    <message>
        <source>Current (force vs gap)</source>
        <translation>電流（力とギャップの関係）</translation>
    </message>
    <message>
        <source>Gap (force vs current)</source>
        <translation>ギャップ（力と電流の関係）</translation>
    </message>
    <message>
        <source>mu(I) degree</source>
        <translation>mu(I) の次数</translation>
    </message>
    <message>
        <source>%1: no measurements</source>
        <translation>%1：実測値がありません</translation>
    </message>
    <message>
        <source>%1, line %2: gap %3 mm cannot be computed</source>
        <translation>%1、%2 行目：ギャップ %3 mm は計算できません</translation>
    </message>
    <message>
        <source>Load measurements first</source>
        <translation>先に実測値を読み込んでください</translation>
    </message>
    <message>
        <source>predicted, fitted mu(I)</source>
        <translation>予測、フィットした mu(I)</translation>
    </message>
    <message>
        <source>predicted, mu = %1</source>
        <translation>予測、mu = %1</translation>
    </message>
    <message>
        <source>%1: the file must end in .png or .pdf</source>
        <translation>%1：ファイルの拡張子は .png または .pdf にしてください</translation>
    </message>
    <message>
        <source>Load measured forces</source>
        <translation>実測の力を読み込む</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV ファイル (*.csv);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 を読み込みました</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>グラフをエクスポート</translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV をエクスポート</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>エクスポートに失敗しました</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s)</source>
        <translation>
            <numerusform>%1：%n 行</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n row(s). Fitted mu(%2 A) = %3; rms residual %4 mN; R^2 = %5</source>
        <translation>
            <numerusform>%1：%n 行。フィットした mu(%2 A) = %3、残差 RMS %4 mN、R^2 = %5</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::LinkDock</name>
    <message>
        <source>Port</source>
        <translation>ポート</translation>
    </message>
    <message>
        <source>A listed serial port, or any path such as /dev/pts/5</source>
        <translation>一覧にあるシリアルポート、または /dev/pts/5 などの任意のパス</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>更新</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>ポート：</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>ボーレート：</translation>
    </message>
    <message>
        <source>Raise DTR (resets a Nano on open)</source>
        <translation>DTR を上げる（オープン時に Nano をリセット）</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>接続</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>切断</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>状態：</translation>
    </message>
    <message>
        <source>Health:</source>
        <translation>健全性：</translation>
    </message>
    <message>
        <source>Schedule</source>
        <translation>スケジュール</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Message slot:</source>
        <translation>メッセージスロット：</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>スクリプト全体</translation>
    </message>
    <message>
        <source>Send:</source>
        <translation>送信：</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>アーム</translation>
    </message>
    <message>
        <source>Upload and arm; the transmitter&apos;s button starts it</source>
        <translation>アップロードしてアーム。送信機のボタンで開始します</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>トリガー</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Every magnet off at once, ahead of the queue, then stop</source>
        <translation>キューより優先してすべての磁石を一斉にオフにし、停止します</translation>
    </message>
    <message>
        <source>Power down all</source>
        <translation>すべて電源オフ</translation>
    </message>
    <message>
        <source>Progress:</source>
        <translation>進捗：</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>ログ</translation>
    </message>
    <message>
        <source>Save log...</source>
        <translation>ログを保存...</translation>
    </message>
    <message>
        <source>Save the link log</source>
        <translation>リンクログを保存</translation>
    </message>
    <message>
        <source>Logs (*.log *.txt)</source>
        <translation>ログ (*.log *.txt)</translation>
    </message>
    <message>
        <source>Type or pick a port first.</source>
        <translation>先にポートを入力または選択してください。</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>未接続</translation>
    </message>
    <message>
        <source>waiting for the transmitter...</source>
        <translation>送信機の応答を待っています...</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>接続済み</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>ストリーミング中</translation>
    </message>
    <message>
        <source>failed (connect again)</source>
        <translation>失敗（再接続してください）</translation>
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
        <translation>現在のステップ</translation>
    </message>
    <message>
        <source>Selected steps</source>
        <translation>選択したステップ</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>保存に失敗しました</translation>
    </message>
    <message>
        <source>The script has no steps: record some in the viewport.</source>
        <translation>スクリプトにステップがありません。ビューで記録してください。</translation>
    </message>
    <message>
        <source>No step is selected.</source>
        <translation>ステップが選択されていません。</translation>
    </message>
    <message>
        <source>Every step has run: go back to send one.</source>
        <translation>すべてのステップが実行済みです。送信するには戻ってください。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: nothing can be sent from there.</source>
        <translation>ステップ %1 は不正です。そこからは何も送信できません。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: the run stops before it.</source>
        <translation>ステップ %1 は不正です。実行はその前で止まります。</translation>
    </message>
    <message>
        <source>Step %1: cube %2 is beyond the 16-bit command word (IDs 1 to %3)</source>
        <translation>ステップ %1: キューブ %2 は 16 ビットのコマンドワードの範囲外です（ID 1～%3）</translation>
    </message>
    <message>
        <source>release</source>
        <translation>解放</translation>
    </message>
    <message>
        <source>Step %1: cube %2 magnet %3 is switched on at PWM duty 0: the cube leaves it off</source>
        <translation>ステップ %1: キューブ %2 の磁石 %3 が PWM デューティ 0 でオンにされます。キューブはオフのままにします</translation>
    </message>
    <message>
        <source>Step %1: PWM duty %2 is outside the transmitter&apos;s 0 to 255; it is sent as %3</source>
        <translation>ステップ %1: PWM デューティ %2 は送信機の 0～255 の範囲外です。%3 として送信します</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>待機中</translation>
    </message>
    <message>
        <source>step %1 of %2, %3</source>
        <translation>ステップ %1 / %2、%3</translation>
    </message>
    <message>
        <source>steps %1 to %2 done</source>
        <translation>ステップ %1～%2 完了</translation>
    </message>
    <message>
        <source>stopped at %1</source>
        <translation>%1 で停止</translation>
    </message>
    <message>
        <source>Cannot save the log: %1</source>
        <translation>ログを保存できません: %1</translation>
    </message>
    <message>
        <source>Raise DTR</source>
        <translation>DTR を上げる</translation>
    </message>
    <message numerus="yes">
        <source>Step %1, %2: slot %3 has %4 commands; one radio message carries %5, so %n spill(s) into the next slot (%6 ms late)</source>
        <translation>
            <numerusform>ステップ %1、%2：スロット %3 には %4 個のコマンドがあります。1 つの無線メッセージは %5 個を運ぶため、%n 個が次のスロットにずれます（%6 ms 遅れ）</numerusform>
        </translation>
    </message>
    <message>
        <source>round trip %1; acknowledged %2, refused %3, sent again %4, errors %5</source>
        <translation>往復 %1；確認 %2、拒否 %3、再送 %4、エラー %5</translation>
    </message>
    <message numerus="yes">
        <source>Steps %1 to %2: %Ln command(s) in %3 slots of %4 ms (%5 s)</source>
        <translation>
            <numerusform>ステップ %1～%2: %Ln コマンド、%4 ms のスロット %3 個（%5 s）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::MainWindow</name>
    <message>
        <source>EVMC projects (*.evmc);;Scripts and shapes (*.json *.csv);;All files (*)</source>
        <translation>EVMC プロジェクト (*.evmc);;スクリプトと形状 (*.json *.csv);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Maneuvers</source>
        <translation>マニューバ</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>リンク</translation>
    </message>
    <message>
        <source>The new language applies from the next start.</source>
        <translation>新しい言語は次回の起動から適用されます。</translation>
    </message>
    <message>
        <source>Ready. Open a project or pick a built-in script in the Maneuvers dock.</source>
        <translation>準備完了。プロジェクトを開くか、マニューバパネルで組み込みスクリプトを選んでください。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>新規(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>開く(&amp;O)...</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As...</source>
        <translation>名前を付けて保存(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Maneuver Mode (select, then click an arrow)</source>
        <translation>マニューバモード(&amp;M)（選択してから矢印をクリック）</translation>
    </message>
    <message>
        <source>&amp;Add Cubes (click a face)</source>
        <translation>キューブを追加(&amp;A)（面をクリック）</translation>
    </message>
    <message>
        <source>Remo&amp;ve Cubes (click a cube)</source>
        <translation>キューブを削除(&amp;V)（キューブをクリック）</translation>
    </message>
    <message>
        <source>&amp;Delete Selection</source>
        <translation>選択を削除(&amp;D)</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>選択を解除(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Fit to View</source>
        <translation>全体を表示(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>パネル(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About EVMC</source>
        <translation>EVMC について(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Qt について(&amp;Q)</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <source>%1[*] - EVMC</source>
        <translation>%1[*] - EVMC</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>プロジェクトに未保存の変更があります。先に保存しますか？</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>開く</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>%1 を開けません</translation>
    </message>
    <message>
        <source>Save As</source>
        <translation>名前を付けて保存</translation>
    </message>
    <message>
        <source>EVMC projects (*.evmc)</source>
        <translation>EVMC プロジェクト (*.evmc)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>保存に失敗しました</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>About EVMC</source>
        <translation>EVMC について</translation>
    </message>
    <message>
        <source>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control: design lattices of ElectroVoxel cubes, script their pivots and traversals, see every electromagnet each phase switches, and stream the commands to the cubes.&lt;/p&gt;&lt;p&gt;After Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control：ElectroVoxel キューブの格子を設計し、ピボットとトラバースをスクリプト化し、各フェーズで切り替わるすべての電磁石を確認し、コマンドをキューブへ送信します。&lt;/p&gt;&lt;p&gt;出典：Nisser ほか、&lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt;（ICRA 2022）。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>プレビュー</translation>
    </message>
    <message>
        <source>Forces</source>
        <translation>力</translation>
    </message>
    <message>
        <source>&amp;Plan to Target...</source>
        <translation>目標へ計画(&amp;P)...</translation>
    </message>
    <message numerus="yes">
        <source>Planned %n maneuver(s)</source>
        <translation>
            <numerusform>%n 個のマニューバを計画しました</numerusform>
        </translation>
    </message>
    <message>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <source>Restart EVMC now in the new language?</source>
        <translation>新しい言語で EVMC を今すぐ再起動しますか？</translation>
    </message>
    <message>
        <source>The run is complete.</source>
        <translation>実行が完了しました。</translation>
    </message>
    <message>
        <source>The run stopped at step %1; every magnet is off.</source>
        <translation>実行はステップ %1 で停止しました。すべての磁石はオフです。</translation>
    </message>
    <message>
        <source>Edit the start</source>
        <translation>開始構成の編集</translation>
    </message>
    <message>
        <source>Cubes are added, removed and moved in the start configuration, before step 1; the view shows the configuration before step %1.

Make this configuration the new start? The steps before it leave the script (Undo brings them back).</source>
        <translation>キューブの追加・削除・移動は開始構成（ステップ 1 の前）で行います。表示はステップ %1 の前の構成です。

この構成を新しい開始にしますか？それより前のステップはスクリプトから外れます（元に戻すで復元できます）。</translation>
    </message>
    <message numerus="yes">
        <source>Plan of %n maneuver(s)</source>
        <translation>
            <numerusform>%n 個のマニューバの計画</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Script</source>
        <translation>スクリプト(&amp;S)</translation>
    </message>
    <message>
        <source>Make This Configuration the &amp;Start</source>
        <translation>この構成を開始にする(&amp;S)</translation>
    </message>
    <message>
        <source>The configuration shown is the new start.</source>
        <translation>表示中の構成が新しい開始構成です。</translation>
    </message>
    <message>
        <source>&amp;Export Script...</source>
        <translation>スクリプトをエクスポート(&amp;E)...</translation>
    </message>
    <message>
        <source>Export Script</source>
        <translation>スクリプトをエクスポート</translation>
    </message>
    <message>
        <source>Scripts (*.json)</source>
        <translation>スクリプト (*.json)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>エクスポートに失敗しました</translation>
    </message>
    <message>
        <source>(step %1 is illegal: run-script stops there)</source>
        <translation>（ステップ %1 は不正です。run-script はそこで止まります）</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %Ln cube(s)</source>
        <translation>
            <numerusform>%1 を開きました：%Ln キューブ</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::ManeuverDock</name>
    <message>
        <source>Release</source>
        <translation>解放</translation>
    </message>
    <message>
        <source>Built-in scripts and shapes</source>
        <translation>組み込みのスクリプトと形状</translation>
    </message>
    <message>
        <source>Open script...</source>
        <translation>スクリプトを開く...</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>ステップ</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>再生</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Stop after the current maneuver</source>
        <translation>現在のマニューバの後で停止</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>今すぐ停止</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>即時</translation>
    </message>
    <message>
        <source>Animation speed: 1 x is real time, 0 skips the animation</source>
        <translation>アニメーション速度：1 x は実時間、0 はアニメーションを省略</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <source>Phase / cube</source>
        <translation>フェーズ / キューブ</translation>
    </message>
    <message>
        <source>Magnet</source>
        <translation>磁石</translation>
    </message>
    <message>
        <source>Polarity</source>
        <translation>極性</translation>
    </message>
    <message>
        <source>Duty</source>
        <translation>デューティ</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>役割</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>キューブ %1 上</translation>
    </message>
    <message>
        <source>Step %1: %2 of cube %3 on cube %4, %5 s</source>
        <translation>ステップ %1：キューブ %4 上のキューブ %3 の%2、%5 秒</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>キューブ %1</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1（%2 秒）</translation>
    </message>
    <message>
        <source>The script has run to its end.</source>
        <translation>スクリプトは最後まで実行されました。</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>script&apos;s</source>
        <translation>スクリプト値</translation>
    </message>
    <message>
        <source>Run the current step</source>
        <translation>現在のステップを実行</translation>
    </message>
    <message>
        <source>Run the steps one after another</source>
        <translation>ステップを順に実行</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Back to the start configuration (step 1)</source>
        <translation>開始構成に戻る（ステップ 1）</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>記録(&amp;R)</translation>
    </message>
    <message>
        <source>On: a click on a green arrow adds the maneuver after the current step. Off: it only previews it</source>
        <translation>オン: 緑の矢印をクリックすると現在のステップの後にマニューバを追加します。オフ: プレビューのみ</translation>
    </message>
    <message>
        <source>&amp;Delete Steps</source>
        <translation>ステップを削除(&amp;D)</translation>
    </message>
    <message>
        <source>Delete the selected steps</source>
        <translation>選択したステップを削除</translation>
    </message>
    <message>
        <source>D&amp;uplicate Steps</source>
        <translation>ステップを複製(&amp;U)</translation>
    </message>
    <message>
        <source>Copy the selected steps after the last of them</source>
        <translation>選択したステップを最後のものの後に複製</translation>
    </message>
    <message>
        <source>Move Steps &amp;Up</source>
        <translation>ステップを上へ(&amp;U)</translation>
    </message>
    <message>
        <source>Move the selected steps one place earlier</source>
        <translation>選択したステップを 1 つ前へ</translation>
    </message>
    <message>
        <source>Move Steps Do&amp;wn</source>
        <translation>ステップを下へ(&amp;W)</translation>
    </message>
    <message>
        <source>Move the selected steps one place later</source>
        <translation>選択したステップを 1 つ後へ</translation>
    </message>
    <message>
        <source>Insert &amp;Wait</source>
        <translation>待ち時間を挿入(&amp;W)</translation>
    </message>
    <message>
        <source>Wait 0.5 s more before the selected step</source>
        <translation>選択したステップの前に 0.5 s 追加で待つ</translation>
    </message>
    <message>
        <source>&amp;Go to Step</source>
        <translation>ステップへ移動(&amp;G)</translation>
    </message>
    <message>
        <source>Show the configuration before the selected step</source>
        <translation>選択したステップの前の構成を表示</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>ステップが選択されていません</translation>
    </message>
    <message>
        <source>Steps:</source>
        <translation>ステップ:</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>記録</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>削除</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>複製</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>上へ</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>下へ</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>待機</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>移動</translation>
    </message>
    <message>
        <source>Selected step</source>
        <translation>選択したステップ</translation>
    </message>
    <message>
        <source>Wait before:</source>
        <translation>前の待ち時間:</translation>
    </message>
    <message>
        <source>Launch:</source>
        <translation>発射:</translation>
    </message>
    <message>
        <source>Travel:</source>
        <translation>移動:</translation>
    </message>
    <message>
        <source>Catch:</source>
        <translation>捕捉:</translation>
    </message>
    <message>
        <source>PWM duty of every magnet of this maneuver, 0..255</source>
        <translation>このマニューバのすべての磁石の PWM デューティ、0..255</translation>
    </message>
    <message>
        <source>PWM duty:</source>
        <translation>PWM デューティ:</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>適用</translation>
    </message>
    <message>
        <source>%1. %2 about %3 %4</source>
        <translation>%1. %2（%3 軸 %4）</translation>
    </message>
    <message>
        <source>(wait %1 s)</source>
        <translation>（%1 s 待機）</translation>
    </message>
    <message>
        <source>[own timing]</source>
        <translation>［個別タイミング］</translation>
    </message>
    <message>
        <source>%1  -- step %2 illegal: %3</source>
        <translation>%1  -- ステップ %2 は不正: %3</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>ステップ %1</translation>
    </message>
    <message>
        <source>The script has no maneuvers: with Record on, click a green arrow.</source>
        <translation>スクリプトにマニューバがありません。記録をオンにして緑の矢印をクリックしてください。</translation>
    </message>
    <message>
        <source>Every step has run.</source>
        <translation>すべてのステップが実行されました。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: %2</source>
        <translation>ステップ %1 は不正です: %2</translation>
    </message>
    <message>
        <source>Stopped before step %1, which is illegal: %2</source>
        <translation>不正なステップ %1 の前で停止しました: %2</translation>
    </message>
    <message>
        <source>Ste&amp;p</source>
        <translation>ステップ実行(&amp;P)</translation>
    </message>
    <message>
        <source>P&amp;lay</source>
        <translation>再生(&amp;L)</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <source>Back to the S&amp;tart</source>
        <translation>開始に戻る(&amp;T)</translation>
    </message>
</context>
<context>
    <name>evmc::app::PlanDialog</name>
    <message>
        <source>Plan to target</source>
        <translation>目標へ計画</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>組み込み：%1</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>ファイル...</translation>
    </message>
    <message>
        <source>Target shape:</source>
        <translation>目標形状：</translation>
    </message>
    <message>
        <source>Place the target anywhere (best translation)</source>
        <translation>目標を任意の位置に配置（最適な平行移動）</translation>
    </message>
    <message>
        <source>Cube types must match</source>
        <translation>キューブの種類の一致が必要</translation>
    </message>
    <message>
        <source>no cap</source>
        <translation>上限なし</translation>
    </message>
    <message>
        <source> maneuvers</source>
        <translation> マニューバ</translation>
    </message>
    <message>
        <source>Move cap:</source>
        <translation>移動上限：</translation>
    </message>
    <message numerus="yes">
        <source>Start: %n cube(s).</source>
        <translation>
            <numerusform>開始：%n 個のキューブ。</numerusform>
        </translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>計画</translation>
    </message>
    <message>
        <source>Load as script</source>
        <translation>スクリプトとして読み込む</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>キャンセル中...</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>目標形状</translation>
    </message>
    <message>
        <source>Shapes and scripts (*.json *.csv);;All files (*)</source>
        <translation>形状とスクリプト (*.json *.csv);;すべてのファイル (*)</translation>
    </message>
    <message numerus="yes">
        <source>Target: %1, %n cube(s).</source>
        <translation>
            <numerusform>目標：%1、%n 個のキューブ。</numerusform>
        </translation>
    </message>
    <message>
        <source>Planning...</source>
        <translation>計画中...</translation>
    </message>
    <message>
        <source>Plan to %1</source>
        <translation>%1 への計画</translation>
    </message>
    <message>
        <source>Planned by EVMC: %1 maneuvers (%2 pivots, %3 traversals), %4 of %5 cubes on the target.</source>
        <translation>EVMC による計画：マニューバ %1 個（ピボット %2、トラバース %3）、目標上のキューブ %5 個中 %4 個。</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>閉じる</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Processor time for the whole planning: building a complete plan, then shortening it</source>
        <translation>計画全体のプロセッサ時間：完全な計画を作り、その後短縮します</translation>
    </message>
    <message>
        <source>Time budget:</source>
        <translation>時間予算：</translation>
    </message>
    <message numerus="yes">
        <source>The target has %n cube(s), the configuration %1: they must be equal.</source>
        <translation>
            <numerusform>目標は %n キューブ、構成は %1 キューブです。同じでなければなりません。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 2 of 2, shortening: the best complete plan has %n maneuver(s); %1 of %2 s of processor time used (Cancel keeps the best plan).</source>
        <translation>
            <numerusform>段階 2/2、短縮中：最良の完全な計画は %n マニューバです。プロセッサ時間 %2 秒のうち %1 秒を使用（キャンセルすると最良の計画を残します）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n cube(s) on the target</source>
        <translation>
            <numerusform>%n キューブ中 %1 個が目標上</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The move cap stopped the plan after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>マニューバ上限により %n マニューバで計画が止まりました：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>No legal way on after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>%n マニューバの後、合法な続きがありません：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>%n マニューバの後にキャンセルしました：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 1 of 2, building a complete plan: %1 of %n cube(s) placed; maneuvers so far: %2.</source>
        <translation>
            <numerusform>段階 1/2、完全な計画を作成中：%n キューブ中 %1 個を配置、これまでのマニューバ：%2。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reached the target in %n maneuver(s) (pivots: %1, traversals: %2); %3 s of processor time, %4 s in all.</source>
        <translation>
            <numerusform>%n マニューバで目標に到達（ピボット：%1、トラバース：%2）。プロセッサ時間 %3 秒、全体 %4 秒。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::PreviewDock</name>
    <message>
        <source>time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>Microgravity</source>
        <translation>微小重力</translation>
    </message>
    <message>
        <source>Air table</source>
        <translation>エアテーブル</translation>
    </message>
    <message>
        <source>Gravity on a table</source>
        <translation>テーブル上の重力</translation>
    </message>
    <message>
        <source>Current maneuver</source>
        <translation>現在のマニューバ</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>スクリプト全体</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>実時間</translation>
    </message>
    <message>
        <source>%1x slow motion</source>
        <translation>%1x スロー</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>実行</translation>
    </message>
    <message>
        <source>Simulate with ODE: magnet forces from the force model, switched by the phase schedule</source>
        <translation>ODE でシミュレート：磁石の力は力モデルから求め、フェーズのスケジュールで切り替えます</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>再生</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>まだ実行していません。</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>ヒンジ角 (度)</translation>
    </message>
    <message>
        <source>force (N): &gt; 0 repels</source>
        <translation>力 (N)：&gt; 0 は反発</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>環境</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>シミュレート</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Simulating...</source>
        <translation>シミュレーション中...</translation>
    </message>
    <message>
        <source>Step %1, cube %2: %3</source>
        <translation>ステップ %1、キューブ %2：%3</translation>
    </message>
    <message>
        <source>hinge angle</source>
        <translation>ヒンジ角</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>ステップ</translation>
    </message>
    <message>
        <source>Cube</source>
        <translation>キューブ</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>Swing (s)</source>
        <translation>スイング (s)</translation>
    </message>
    <message>
        <source>Caught (s)</source>
        <translation>キャッチ (s)</translation>
    </message>
    <message>
        <source>Caught: %1 of %2.</source>
        <translation>キャッチ: %2 件中 %1 件。</translation>
    </message>
    <message>
        <source>Force law</source>
        <translation>力の法則</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874</source>
        <translation>論文の mu = 874</translation>
    </message>
    <message>
        <source>Physical core</source>
        <translation>物理コア</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874 holds at every current (the force grows with I^2); the physical core saturates, with nothing fitted (its force table takes a few seconds on the first run); a calibrated mu(I) comes from the Forces dock</source>
        <translation>論文の mu = 874 は全電流で一定です（力は I^2 で増加）。物理コアは飽和し、フィットはありません（力テーブルは初回に数秒かかります）。校正済み mu(I) は力パネルから得られます</translation>
    </message>
    <message>
        <source>Calibrated mu(I)</source>
        <translation>校正済み mu(I)</translation>
    </message>
    <message>
        <source>New measurements were loaded: calibrate again in the Forces dock to use mu(I); the paper&apos;s mu is chosen until then</source>
        <translation>新しい測定値が読み込まれました。mu(I) を使うには Forces ドックで再度キャリブレーションしてください。それまでは論文の mu を使います</translation>
    </message>
</context>
<context>
    <name>evmc::app::Renderer</name>
    <message>
        <source>cannot create an OpenGL 3.3 core context</source>
        <translation>OpenGL 3.3 コアコンテキストを作成できません</translation>
    </message>
    <message>
        <source>cannot make the OpenGL context current</source>
        <translation>OpenGL コンテキストをカレントにできません</translation>
    </message>
    <message>
        <source>the OpenGL shaders do not build: %1</source>
        <translation>OpenGL シェーダーをビルドできません：%1</translation>
    </message>
</context>
<context>
    <name>evmc::app::SettingsDock</name>
    <message>
        <source>Show cube IDs</source>
        <translation>キューブ ID を表示</translation>
    </message>
    <message>
        <source>Show magnet IDs and polarities</source>
        <translation>磁石 ID と極性を表示</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>即時</translation>
    </message>
    <message>
        <source>Animation speed:</source>
        <translation>アニメーション速度：</translation>
    </message>
    <message>
        <source>Detailed (frame, connectors, magnets)</source>
        <translation>詳細（フレーム、コネクタ、磁石）</translation>
    </message>
    <message>
        <source>Proxy (plain cubes, fastest)</source>
        <translation>簡易（単純なキューブ、最速）</translation>
    </message>
    <message>
        <source>Render fidelity:</source>
        <translation>描画の詳細度：</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>システムの言語</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>言語：</translation>
    </message>
    <message>
        <source>Show occupancy requirements</source>
        <translation>占有条件を表示</translation>
    </message>
    <message>
        <source>For the maneuver under the mouse or the script&apos;s next one: green cells must be empty, amber cells occupied</source>
        <translation>マウスの下のマニューバ、またはスクリプトの次のマニューバについて：緑のセルは空、琥珀色のセルは占有が必要です</translation>
    </message>
    <message>
        <source>A new language applies from the next start (the window offers to restart).</source>
        <translation>新しい言語は次回の起動から適用されます（ウィンドウが再起動を提案します）。</translation>
    </message>
    <message>
        <source>Detailed</source>
        <translation>詳細</translation>
    </message>
    <message>
        <source>Proxy</source>
        <translation>簡易</translation>
    </message>
</context>
<context>
    <name>evmc::app::Viewport</name>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>キューブ %1、%2 軸 %3</translation>
    </message>
    <message>
        <source>counter-clockwise</source>
        <translation>反時計回り</translation>
    </message>
    <message>
        <source>clockwise</source>
        <translation>時計回り</translation>
    </message>
    <message>
        <source>%1: pivot (180 degrees) on cube %2</source>
        <translation>%1：キューブ %2 上でピボット（180 度）</translation>
    </message>
    <message>
        <source>%1: traversal (90 degrees) along cube %2 to cube %3</source>
        <translation>%1：キューブ %2 に沿ってキューブ %3 へトラバース（90 度）</translation>
    </message>
    <message>
        <source>%1: not possible: %2</source>
        <translation>%1：実行できません：%2</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>拒否：%1</translation>
    </message>
    <message>
        <source>Pivot of cube %1 on cube %2</source>
        <translation>キューブ %2 上のキューブ %1 のピボット</translation>
    </message>
    <message>
        <source>Traversal of cube %1 along cube %2</source>
        <translation>キューブ %2 に沿ったキューブ %1 のトラバース</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is not available: %1</source>
        <translation>OpenGL 3.3 が使えません：%1</translation>
    </message>
    <message>
        <source>Cannot add a cube: %1</source>
        <translation>キューブを追加できません：%1</translation>
    </message>
    <message>
        <source>Cannot remove cube %1: %2</source>
        <translation>キューブ %1 を削除できません：%2</translation>
    </message>
    <message>
        <source>Cube %1 at %2</source>
        <translation>キューブ %1（位置 %2）</translation>
    </message>
    <message>
        <source>Cannot move the selection: %1</source>
        <translation>選択を移動できません：%1</translation>
    </message>
    <message>
        <source>Cannot remove the selection: %1</source>
        <translation>選択を削除できません：%1</translation>
    </message>
    <message>
        <source>%1 of cube %2, phase %3 of 3: %4</source>
        <translation>キューブ %2 の%1、フェーズ %3/3：%4</translation>
    </message>
    <message>
        <source>Pivot</source>
        <translation>ピボット</translation>
    </message>
    <message>
        <source>Traversal</source>
        <translation>トラバース</translation>
    </message>
    <message>
        <source>must be empty</source>
        <translation>空である必要</translation>
    </message>
    <message>
        <source>must be occupied</source>
        <translation>占有されている必要</translation>
    </message>
    <message>
        <source>A run is being streamed: the view follows it.</source>
        <translation>実行を送信中です。ビューはそれに従います。</translation>
    </message>
    <message>
        <source>%1: recorded as step %2</source>
        <translation>%1: ステップ %2 として記録</translation>
    </message>
    <message>
        <source>%1: preview only, recording is off (the script is unchanged)</source>
        <translation>%1: プレビューのみ、記録はオフです（スクリプトは変更されません）</translation>
    </message>
    <message>
        <source>Run stopped at step %1: every magnet off</source>
        <translation>ステップ %1 で実行停止: すべての磁石オフ</translation>
    </message>
    <message>
        <source>target of the plan</source>
        <translation>計画の目標</translation>
    </message>
</context>
<context>
    <name>evmc::app::cli::Text</name>
    <message>
        <source>Time the 3D renderer on N cubes and print milliseconds per frame</source>
        <translation>N 個のキューブで 3D レンダラーを計測し、1 フレームあたりのミリ秒を表示</translation>
    </message>
    <message>
        <source>Validate a shape or script file and report every error</source>
        <translation>形状ファイルまたはスクリプトファイルを検証し、すべてのエラーを報告</translation>
    </message>
    <message>
        <source>Decode a 16-bit command word</source>
        <translation>16 ビットのコマンドワードをデコード</translation>
    </message>
    <message>
        <source>Encode a magnet command as a 16-bit word</source>
        <translation>磁石コマンドを 16 ビットのワードにエンコード</translation>
    </message>
    <message>
        <source>Write a script&apos;s timed command schedule as a C header or CSV</source>
        <translation>スクリプトの時間付きコマンドスケジュールを C ヘッダーまたは CSV として書き出す</translation>
    </message>
    <message>
        <source>Render a configuration to an image with the 3D renderer</source>
        <translation>3D レンダラーで構成を画像に描画</translation>
    </message>
    <message>
        <source>Replay a script and print every maneuver&apos;s magnet assignments</source>
        <translation>スクリプトを再生し、各マニューバの磁石割り当てを表示</translation>
    </message>
    <message>
        <source>Stream a script to the transmitter over a serial port</source>
        <translation>シリアルポート経由でスクリプトを送信機へストリーミング</translation>
    </message>
    <message>
        <source>Usage: evmc [command] [options]</source>
        <translation>使い方: evmc [command] [options]</translation>
    </message>
    <message>
        <source>Without a command, evmc opens the main window.</source>
        <translation>コマンドを指定しない場合、evmc はメインウィンドウを開きます。</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>コマンド：</translation>
    </message>
    <message>
        <source>Run &apos;evmc &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>コマンドのオプションは &apos;evmc &lt;command&gt; --help&apos; で確認できます。</translation>
    </message>
    <message>
        <source>Exit codes: 0 success, 1 illegal maneuver, 2 bad input, 3 run-time failure.</source>
        <translation>終了コード：0 成功、1 不正なマニューバ、2 不正な入力、3 実行時エラー。</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in %1</source>
        <translation>
            <numerusform>%1 に %n 件のエラー</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>不明なコマンド &apos;%1&apos;</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in the coil file %1</source>
        <translation>
            <numerusform>コイルファイル %1 にエラーが %n 件</numerusform>
        </translation>
    </message>
    <message>
        <source>evmc coil info: the electromagnet&apos;s wire length, resistance, copper mass, inductance, time constant and power. Without --coil, the paper&apos;s coil (800 turns of 34 AWG on a 3.25 x 55.5 mm Fair-Rite 77 rod).</source>
        <translation>evmc coil info：電磁石の線長、抵抗、銅の質量、インダクタンス、時定数、電力を表示します。--coil を指定しない場合は論文のコイル（3.25 x 55.5 mm の Fair-Rite 77 ロッドに 34 AWG を 800 回巻き）を使います。</translation>
    </message>
    <message>
        <source>The subcommand (info)</source>
        <translation>サブコマンド (info)</translation>
    </message>
    <message>
        <source>Coil file (JSON, see docs/forces.md)</source>
        <translation>コイルファイル（JSON、docs/forces.md を参照）</translation>
    </message>
    <message>
        <source>Supply voltage for current and power (default: the drive current)</source>
        <translation>電流と電力の計算に使う電源電圧（既定：駆動電流）</translation>
    </message>
    <message>
        <source>usage: evmc coil info [--coil FILE] [--voltage V] (see &apos;evmc coil --help&apos;)</source>
        <translation>使い方: evmc coil info [--coil FILE] [--voltage V]（&apos;evmc coil --help&apos; を参照）</translation>
    </message>
    <message>
        <source>--voltage &apos;%1&apos; is not a positive number of volts</source>
        <translation>--voltage &apos;%1&apos; は正のボルト数ではありません</translation>
    </message>
    <message>
        <source>Coil: %1 turns in %2 layer(s) of %3 AWG on a %4 mm x %5 mm core</source>
        <translation>コイル：%4 mm x %5 mm のコアに %3 AWG を %2 層で %1 回巻き</translation>
    </message>
    <message>
        <source>wire: %1 mm copper, %2 mm insulated; pitch %3 mm; %4 turns per layer</source>
        <translation>線：銅線径 %1 mm、被覆込み %2 mm、ピッチ %3 mm、1 層あたり %4 回巻き</translation>
    </message>
    <message>
        <source>winding: %1 mm long, filament radius %2 mm (first layer), outside radius %3 mm</source>
        <translation>巻線：長さ %1 mm、フィラメント半径 %2 mm（第 1 層）、外半径 %3 mm</translation>
    </message>
    <message>
        <source>Wire length: %1 m</source>
        <translation>線長：%1 m</translation>
    </message>
    <message>
        <source>Resistance (copper, 20 C): %1 ohm</source>
        <translation>抵抗（銅、20 °C）：%1 Ω</translation>
    </message>
    <message>
        <source>(measured: %1 ohm)</source>
        <translation>（実測：%1 Ω）</translation>
    </message>
    <message>
        <source>Copper mass: %1 g</source>
        <translation>銅の質量：%1 g</translation>
    </message>
    <message>
        <source>Inductance (Wheeler): air core %1 mH, with the rod %2 mH (estimate)</source>
        <translation>インダクタンス (Wheeler)：空芯 %1 mH、ロッドあり %2 mH（推定）</translation>
    </message>
    <message>
        <source>(measured: %1 mH)</source>
        <translation>（実測：%1 mH）</translation>
    </message>
    <message>
        <source>Time constant L/R: %1 ms (%2)</source>
        <translation>時定数 L/R：%1 ms（%2）</translation>
    </message>
    <message>
        <source>measured L and R</source>
        <translation>実測した L と R</translation>
    </message>
    <message>
        <source>estimated values</source>
        <translation>推定値</translation>
    </message>
    <message>
        <source>Core: demagnetizing factor %1, apparent permeability %2 (initial %3), saturation %4 T; effective mu for forces %5</source>
        <translation>コア：反磁界係数 %1、見かけの透磁率 %2（初透磁率 %3）、飽和 %4 T、力計算用の実効 mu %5</translation>
    </message>
    <message>
        <source>At %1 V: %2 A, %3 W (R = %4 ohm)</source>
        <translation>%1 V 時：%2 A、%3 W（R = %4 Ω）</translation>
    </message>
    <message>
        <source>At the drive current: %1 V for %2 A, %3 W (R = %4 ohm)</source>
        <translation>駆動電流時：%2 A に対して %1 V、%3 W（R = %4 Ω）</translation>
    </message>
    <message>
        <source>Steady state reached (99 %) after %1 ms</source>
        <translation>%1 ms 後に定常状態 (99 %) に到達</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>注：%1</translation>
    </message>
    <message>
        <source>Usage: evmc encode CUBE MAGNET POLARITY</source>
        <translation>使い方: evmc encode CUBE MAGNET POLARITY</translation>
    </message>
    <message>
        <source>Prints the 16-bit signed command word for cube ID 1..511, magnet ID 1..12 and polarity -1, 0 or +1.</source>
        <translation>キューブ ID 1..511、磁石 ID 1..12、極性 -1、0、+1 に対する 16 ビット符号付きコマンドワードを表示します。</translation>
    </message>
    <message>
        <source>encode takes three arguments: CUBE MAGNET POLARITY (see &apos;evmc encode --help&apos;)</source>
        <translation>encode には引数を 3 つ指定します：CUBE MAGNET POLARITY（&apos;evmc encode --help&apos; を参照）</translation>
    </message>
    <message>
        <source>CUBE &apos;%1&apos; is not a cube ID in 1..%2</source>
        <translation>CUBE &apos;%1&apos; は 1..%2 のキューブ ID ではありません</translation>
    </message>
    <message>
        <source>MAGNET &apos;%1&apos; is not a magnet ID in 1..12</source>
        <translation>MAGNET &apos;%1&apos; は 1..12 の磁石 ID ではありません</translation>
    </message>
    <message>
        <source>POLARITY &apos;%1&apos; is not -1, 0 or +1</source>
        <translation>POLARITY &apos;%1&apos; は -1、0、+1 のいずれでもありません</translation>
    </message>
    <message>
        <source>Usage: evmc decode VALUE</source>
        <translation>使い方: evmc decode VALUE</translation>
    </message>
    <message>
        <source>Decodes a 16-bit command word, given as a signed decimal (-32768..32767) or as hex (0x0000..0xFFFF).</source>
        <translation>16 ビットのコマンドワードをデコードします。値は符号付き 10 進数 (-32768..32767) または 16 進数 (0x0000..0xFFFF) で指定します。</translation>
    </message>
    <message>
        <source>decode takes one argument: VALUE (see &apos;evmc decode --help&apos;)</source>
        <translation>decode には引数を 1 つ指定します：VALUE（&apos;evmc decode --help&apos; を参照）</translation>
    </message>
    <message>
        <source>VALUE &apos;%1&apos; is not a 16-bit word (-32768..32767 or 0x0000..0xFFFF)</source>
        <translation>VALUE &apos;%1&apos; は 16 ビットのワードではありません（-32768..32767 または 0x0000..0xFFFF）</translation>
    </message>
    <message>
        <source>invalid word: cube ID 0 in a magnet command</source>
        <translation>無効なワード：磁石コマンドのキューブ ID が 0 です</translation>
    </message>
    <message>
        <source>invalid word: magnet ID outside 1..12</source>
        <translation>無効なワード：磁石 ID が 1..12 の範囲外です</translation>
    </message>
    <message>
        <source>invalid word: polarity code 2 is not defined</source>
        <translation>無効なワード：極性コード 2 は定義されていません</translation>
    </message>
    <message>
        <source>invalid word: unknown control opcode</source>
        <translation>無効なワード：不明な制御オペコード</translation>
    </message>
    <message>
        <source>invalid word: reserved bits are set</source>
        <translation>無効なワード：予約ビットが設定されています</translation>
    </message>
    <message>
        <source>every cube</source>
        <translation>すべてのキューブ</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>キューブ %1</translation>
    </message>
    <message>
        <source>control %1 for %2</source>
        <translation>制御 %1（対象：%2）</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3</source>
        <translation>キューブ %1 磁石 %2 極性 %3</translation>
    </message>
    <message>
        <source>Writes the timed command schedule of a script: every magnet command in its message slot, as a C header (an array to flash into a microcontroller) or as CSV.</source>
        <translation>スクリプトの時間付きコマンドスケジュール（各磁石コマンドとそのメッセージスロット）を、C ヘッダー（マイコンに書き込む配列）または CSV として書き出します。</translation>
    </message>
    <message>
        <source>Script file (.json)</source>
        <translation>スクリプトファイル (.json)</translation>
    </message>
    <message>
        <source>c-header or csv</source>
        <translation>c-header または csv</translation>
    </message>
    <message>
        <source>Write to OUT instead of the standard output</source>
        <translation>標準出力の代わりに OUT に書き出す</translation>
    </message>
    <message>
        <source>Message slot in ms (default 20)</source>
        <translation>メッセージスロット (ms)（既定 20）</translation>
    </message>
    <message>
        <source>export-commands takes one FILE (see &apos;evmc export-commands --help&apos;)</source>
        <translation>export-commands には FILE を 1 つ指定します（&apos;evmc export-commands --help&apos; を参照）</translation>
    </message>
    <message>
        <source>--format c-header|csv is required</source>
        <translation>--format c-header|csv が必要です</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not c-header or csv</source>
        <translation>--format &apos;%1&apos; は c-header でも csv でもありません</translation>
    </message>
    <message>
        <source>--slot-ms &apos;%1&apos; is not a number from %2 to 255</source>
        <translation>--slot-ms &apos;%1&apos; は %2 から 255 までの数ではありません</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Coil file (JSON; default: the paper&apos;s coil)</source>
        <translation>コイルファイル（JSON、既定：論文のコイル）</translation>
    </message>
    <message>
        <source>edge (side by side, as in a cube edge; default) or coaxial</source>
        <translation>edge（キューブの辺のように横並び、既定）または coaxial</translation>
    </message>
    <message>
        <source>loops (semi-analytic, default) or ampere (the paper&apos;s sum)</source>
        <translation>loops（半解析、既定）または ampere（論文の総和）</translation>
    </message>
    <message>
        <source>Ampere elements per coil (default 8000, the paper&apos;s)</source>
        <translation>コイルあたりのアンペール要素数（既定 8000、論文の値）</translation>
    </message>
    <message>
        <source>helix (default) or loops: the wire path</source>
        <translation>helix（既定）または loops：導線の経路</translation>
    </message>
    <message>
        <source>mu (the paper&apos;s effective permeability; default), physical or air</source>
        <translation>mu（論文の実効透磁率、既定）、physical または air</translation>
    </message>
    <message>
        <source>Constant effective permeability (default: the coil&apos;s, 874)</source>
        <translation>一定の実効透磁率（既定：コイルの値、874）</translation>
    </message>
    <message>
        <source>mu(I) from a fit.json written by &apos;evmc forces calibrate&apos;</source>
        <translation>&apos;evmc forces calibrate&apos; が書き出した fit.json による mu(I)</translation>
    </message>
    <message>
        <source>Threads (default: all cores)</source>
        <translation>スレッド数（既定：全コア）</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>&apos;%1&apos; を開けません：%2</translation>
    </message>
    <message>
        <source>%1: no &quot;coefficients&quot; array (a fit.json from &apos;evmc forces calibrate&apos;)</source>
        <translation>%1：&quot;coefficients&quot; 配列がありません（&apos;evmc forces calibrate&apos; の fit.json が必要です）</translation>
    </message>
    <message>
        <source>%1:%2:%3: not valid JSON: %4</source>
        <translation>%1:%2:%3：有効な JSON ではありません：%4</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: expected a number</source>
        <translation>%1:%2:%3：coefficients：数値が必要です</translation>
    </message>
    <message>
        <source>--arrangement &apos;%1&apos; is not edge or coaxial</source>
        <translation>--arrangement &apos;%1&apos; は edge でも coaxial でもありません</translation>
    </message>
    <message>
        <source>--method &apos;%1&apos; is not loops or ampere</source>
        <translation>--method &apos;%1&apos; は loops でも ampere でもありません</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu, physical or air</source>
        <translation>--core &apos;%1&apos; は mu、physical、air のいずれでもありません</translation>
    </message>
    <message>
        <source>--filament &apos;%1&apos; is not helix or loops</source>
        <translation>--filament &apos;%1&apos; は helix でも loops でもありません</translation>
    </message>
    <message>
        <source>--threads &apos;%1&apos; is not a number of 0..256</source>
        <translation>--threads &apos;%1&apos; は 0..256 の数ではありません</translation>
    </message>
    <message>
        <source>give --mu or --fit, not both</source>
        <translation>--mu と --fit はどちらか一方だけを指定してください</translation>
    </message>
    <message>
        <source>at a gap of %1 mm: %2</source>
        <translation>ギャップ %1 mm で：%2</translation>
    </message>
    <message>
        <source>Force between two coils over a range of gaps at one current (both coils at that current, like polarities). force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>1 つの電流で、ギャップの範囲にわたる 2 つのコイル間の力を計算します（両コイルとも同じ電流、同極性）。force_N はコイル 1 からコイル 2 への直線方向の成分で、正は反発です。</translation>
    </message>
    <message>
        <source>Gaps in mm: FROM:TO:STEP or a list (default 0.5:20:0.5)</source>
        <translation>ギャップ (mm)：FROM:TO:STEP またはリスト（既定 0.5:20:0.5）</translation>
    </message>
    <message>
        <source>Current in A (default: the coil&apos;s, 1.2)</source>
        <translation>電流 (A)（既定：コイルの値、1.2）</translation>
    </message>
    <message>
        <source>CSV output (default: standard output)</source>
        <translation>CSV 出力（既定：標準出力）</translation>
    </message>
    <message>
        <source>Plot of force against gap (.png or .pdf)</source>
        <translation>力とギャップの関係のグラフ (.png または .pdf)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not FROM:TO:STEP or a list of millimetres</source>
        <translation>--gap &apos;%1&apos; は FROM:TO:STEP でもミリメートルのリストでもありません</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not a number of amperes</source>
        <translation>--current &apos;%1&apos; はアンペア数ではありません</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s) by the %1 method in %2 s; wrote %3</source>
        <translation>
            <numerusform>%1 法でギャップ %n 点を %2 s で計算し、%3 を書き出しました</numerusform>
        </translation>
    </message>
    <message>
        <source>Force between two coils (%1, %2 A, core: %3)</source>
        <translation>2 つのコイル間の力（%1、%2 A、コア：%3）</translation>
    </message>
    <message>
        <source>gap (mm)</source>
        <translation>ギャップ (mm)</translation>
    </message>
    <message>
        <source>force (mN, &gt; 0 repels)</source>
        <translation>力（mN、&gt; 0 は反発）</translation>
    </message>
    <message>
        <source>%1 method</source>
        <translation>%1 法</translation>
    </message>
    <message>
        <source>Builds (or confirms up to date) a cached force table over gap x current, which the physics preview interpolates. Like polarities; force along coil 1 -&gt; coil 2.</source>
        <translation>ギャップ x 電流のキャッシュ済み力テーブルを構築（または最新であることを確認）します。物理プレビューはこれを補間します。同極性、力はコイル 1 -&gt; コイル 2 の方向です。</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5:20:0.5)</source>
        <translation>ギャップ (mm)（既定 0.5:20:0.5）</translation>
    </message>
    <message>
        <source>Currents in A (default 0:1.2:0.05)</source>
        <translation>電流 (A)（既定 0:1.2:0.05）</translation>
    </message>
    <message>
        <source>The table file (CSV)</source>
        <translation>テーブルファイル (CSV)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; needs at least two gaps in millimetres</source>
        <translation>--gap &apos;%1&apos; にはミリメートル単位のギャップが 2 つ以上必要です</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not FROM:TO:STEP or a list of amperes</source>
        <translation>--current &apos;%1&apos; は FROM:TO:STEP でもアンペアのリストでもありません</translation>
    </message>
    <message>
        <source>forces table needs --out FILE</source>
        <translation>forces table には --out FILE が必要です</translation>
    </message>
    <message>
        <source>cannot save the table: %1</source>
        <translation>テーブルを保存できません：%1</translation>
    </message>
    <message>
        <source>Built %1 (%2 gaps x %3 currents) in %4 s</source>
        <translation>%1 を構築しました（ギャップ %2 x 電流 %3）、所要 %4 s</translation>
    </message>
    <message>
        <source>%1 is up to date (%2 gaps x %3 currents); checked in %4 s</source>
        <translation>%1 は最新です（ギャップ %2 x 電流 %3）。確認に %4 s</translation>
    </message>
    <message>
        <source>Usage: evmc forces &lt;subcommand&gt; [options] (&apos;evmc forces &lt;subcommand&gt; --help&apos; for its options)</source>
        <translation>使い方: evmc forces &lt;subcommand&gt; [options]（オプションは &apos;evmc forces &lt;subcommand&gt; --help&apos; で確認）</translation>
    </message>
    <message>
        <source>force over a range of gaps at one current (CSV, plot)</source>
        <translation>1 つの電流でのギャップ範囲にわたる力（CSV、グラフ）</translation>
    </message>
    <message>
        <source>fit mu(I) to measured forces (CSV: current_A, gap_mm, force_N, trial)</source>
        <translation>実測の力に mu(I) をフィット（CSV：current_A, gap_mm, force_N, trial）</translation>
    </message>
    <message>
        <source>the Ampere sum against the loop method at 10, 40, 160 elements per turn</source>
        <translation>1 巻きあたり 10、40、160 要素でのアンペール和とループ法の比較</translation>
    </message>
    <message>
        <source>build the cached gap x current force table the preview reads</source>
        <translation>プレビューが読み込むギャップ x 電流のキャッシュ済み力テーブルを構築</translation>
    </message>
    <message>
        <source>write a synthetic measurement file for trying calibrate</source>
        <translation>calibrate を試すための合成測定ファイルを書き出す</translation>
    </message>
    <message>
        <source>Image file to write (PNG, JPEG, ...).</source>
        <translation>書き出す画像ファイル（PNG、JPEG など）。</translation>
    </message>
    <message>
        <source>Image size, default 1024x768.</source>
        <translation>画像サイズ。既定値 1024x768。</translation>
    </message>
    <message>
        <source>Label every cube with its ID.</source>
        <translation>各キューブに ID を表示。</translation>
    </message>
    <message>
        <source>Label the magnets with their IDs.</source>
        <translation>磁石に ID を表示。</translation>
    </message>
    <message>
        <source>proxy or detailed (default).</source>
        <translation>proxy または detailed（既定）。</translation>
    </message>
    <message>
        <source>Usage: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</source>
        <translation>使い方: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</translation>
    </message>
    <message>
        <source>Renders a project, script or shape with the application&apos;s renderer (needs a display, e.g. xvfb-run).</source>
        <translation>アプリのレンダラーでプロジェクト、スクリプト、形状を描画します（ディスプレイが必要です。例：xvfb-run）。</translation>
    </message>
    <message>
        <source>render takes one FILE (see &apos;evmc render --help&apos;)</source>
        <translation>render には FILE を 1 つ指定します（&apos;evmc render --help&apos; を参照）</translation>
    </message>
    <message>
        <source>render needs --out IMAGE</source>
        <translation>render には --out IMAGE が必要です</translation>
    </message>
    <message>
        <source>--size &apos;%1&apos; is not WxH with each side in 16..8192</source>
        <translation>--size &apos;%1&apos; は各辺 16..8192 の WxH ではありません</translation>
    </message>
    <message>
        <source>--fidelity &apos;%1&apos; is neither proxy nor detailed</source>
        <translation>--fidelity &apos;%1&apos; は proxy でも detailed でもありません</translation>
    </message>
    <message>
        <source>cannot tell the image format of &apos;%1&apos; (use .png, .jpg, ...)</source>
        <translation>&apos;%1&apos; の画像形式が判別できません（.png、.jpg などを使ってください）</translation>
    </message>
    <message numerus="yes">
        <source>wrote %1 (%2x%3, %n cube(s))</source>
        <translation>
            <numerusform>%1 を書き出しました（%2x%3、%n 個のキューブ）</numerusform>
        </translation>
    </message>
    <message>
        <source>Number of cubes (a solid block), default 1000.</source>
        <translation>キューブの数（中身の詰まったブロック）。既定値 1000。</translation>
    </message>
    <message>
        <source>Frames to time, default 100.</source>
        <translation>計測するフレーム数。既定値 100。</translation>
    </message>
    <message>
        <source>Frame size, default 1280x800.</source>
        <translation>フレームサイズ。既定値 1280x800。</translation>
    </message>
    <message>
        <source>--cubes &apos;%1&apos; is not a number in 1..1000000</source>
        <translation>--cubes &apos;%1&apos; は 1..1000000 の数ではありません</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not a number in 1..100000</source>
        <translation>--frames &apos;%1&apos; は 1..100000 の数ではありません</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3 duty %4 (%5)</source>
        <translation>キューブ %1 磁石 %2 極性 %3 デューティ比 %4（%5）</translation>
    </message>
    <message>
        <source>word %1 (%2)</source>
        <translation>ワード %1（%2）</translation>
    </message>
    <message>
        <source>no word: cube ID above 511</source>
        <translation>ワードなし：キューブ ID が 511 を超えています</translation>
    </message>
    <message>
        <source>pivot (180 degrees)</source>
        <translation>ピボット（180 度）</translation>
    </message>
    <message>
        <source>traversal (90 degrees)</source>
        <translation>トラバース（90 度）</translation>
    </message>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>キューブ %1、%2 軸 %3</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>キューブ %1 上</translation>
    </message>
    <message>
        <source>Replays a script on the motion rules and prints, per maneuver, the request, the resolved kind, pivot and destination cells, and each phase&apos;s magnet assignments with their encoded commands. An illegal step is reported with its number after the steps that ran; the exit code is then 1.</source>
        <translation>スクリプトを動作規則に従って再生し、マニューバごとに要求、決定された種類、ピボットセルと移動先セル、各フェーズの磁石割り当てとエンコードされたコマンドを表示します。不正なステップは、実行できたステップの後にその番号とともに報告され、その場合の終了コードは 1 です。</translation>
    </message>
    <message>
        <source>Script (.json) or shape (.json, .csv) file</source>
        <translation>スクリプト (.json) または形状 (.json, .csv) ファイル</translation>
    </message>
    <message>
        <source>Output format: text, json or csv (default text)</source>
        <translation>出力形式：text、json または csv（既定 text）</translation>
    </message>
    <message>
        <source>run-script takes one FILE (see &apos;evmc run-script --help&apos;)</source>
        <translation>run-script には FILE を 1 つ指定します（&apos;evmc run-script --help&apos; を参照）</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not text, json or csv</source>
        <translation>--format &apos;%1&apos; は text、json、csv のいずれでもありません</translation>
    </message>
    <message>
        <source>step %1 (%2, line %3) is illegal: %4</source>
        <translation>ステップ %1（%2、%3 行目）は不正です：%4</translation>
    </message>
    <message>
        <source>Script: %1 (%2 cubes, %3 maneuvers)</source>
        <translation>スクリプト：%1（キューブ %2 個、マニューバ %3 個）</translation>
    </message>
    <message>
        <source>Step %1 at %2 s: %3</source>
        <translation>ステップ %1（%2 s）：%3</translation>
    </message>
    <message>
        <source>%1 on cube %2 (pivot cell %3), caught by cube %4; cell %5 -&gt; %6</source>
        <translation>キューブ %2 上の %1（ピボットセル %3）、キューブ %4 が捕捉。セル %5 -&gt; %6</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1（%2 s）</translation>
    </message>
    <message>
        <source>Release (all off)</source>
        <translation>解放（すべてオフ）</translation>
    </message>
    <message>
        <source>%1 of %2 maneuvers ran, %3 s in all.</source>
        <translation>%2 個中 %1 個のマニューバを実行、合計 %3 s。</translation>
    </message>
    <message>
        <source>Usage: evmc check FILE...</source>
        <translation>使い方: evmc check FILE...</translation>
    </message>
    <message>
        <source>Validates shape and script files (.json, .csv) and reports every error with its file, line, column and field. A script is also replayed, so an illegal maneuver is reported too.</source>
        <translation>形状ファイルとスクリプトファイル (.json, .csv) を検証し、すべてのエラーをファイル、行、列、フィールドとともに報告します。スクリプトは再生もされるため、不正なマニューバも報告されます。</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n error(s)</source>
        <translation>
            <numerusform>%1：エラー %n 件</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: step %2 of %3 is illegal</source>
        <translation>%1：ステップ %2/%3 は不正です</translation>
    </message>
    <message>
        <source>%1: OK (%2 cubes, %3 maneuvers)</source>
        <translation>%1：OK（キューブ %2 個、マニューバ %3 個）</translation>
    </message>
    <message>
        <source>Serial port or pty path</source>
        <translation>シリアルポートまたは pty のパス</translation>
    </message>
    <message>
        <source>Start at once instead of waiting for the button</source>
        <translation>ボタンを待たずにすぐ開始</translation>
    </message>
    <message>
        <source>Write every frame sent and received, with times, to FILE</source>
        <translation>送受信したすべてのフレームを時刻付きで FILE に書き出す</translation>
    </message>
    <message>
        <source>Baud rate (default 115200)</source>
        <translation>ボーレート（既定 115200）</translation>
    </message>
    <message>
        <source>Send only maneuver N (1-based)</source>
        <translation>マニューバ N のみ送信（1 始まり）</translation>
    </message>
    <message>
        <source>Leave DTR low (no reset of a Nano on open)</source>
        <translation>DTR を Low のままにする（オープン時に Nano をリセットしない）</translation>
    </message>
    <message>
        <source>Seconds to wait for the first answer (default 4)</source>
        <translation>最初の応答を待つ秒数（既定 4）</translation>
    </message>
    <message>
        <source>stream needs --port PATH and --script FILE (see &apos;evmc stream --help&apos;)</source>
        <translation>stream には --port PATH と --script FILE が必要です（&apos;evmc stream --help&apos; を参照）</translation>
    </message>
    <message>
        <source>--baud &apos;%1&apos; is not a positive number</source>
        <translation>--baud &apos;%1&apos; は正の数ではありません</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step number (1, 2, ...)</source>
        <translation>--step &apos;%1&apos; はステップ番号 (1, 2, ...) ではありません</translation>
    </message>
    <message>
        <source>--boot-wait &apos;%1&apos; is not a number of seconds up to 60</source>
        <translation>--boot-wait &apos;%1&apos; は 60 以下の秒数ではありません</translation>
    </message>
    <message>
        <source>%1: the script has no magnet commands to send</source>
        <translation>%1：スクリプトに送信する磁石コマンドがありません</translation>
    </message>
    <message>
        <source>Transmitter on %1 answered; sending %2 commands in %3 slots of %4 ms (%5 s).</source>
        <translation>%1 の送信機が応答しました。%4 ms のスロット %3 個で %2 個のコマンドを送信します（%5 s）。</translation>
    </message>
    <message>
        <source>Armed: press the transmitter&apos;s trigger button to start.</source>
        <translation>アーム済み：送信機のトリガーボタンを押すと開始します。</translation>
    </message>
    <message>
        <source>slot %1 of %2, %3 of %4 commands uploaded</source>
        <translation>スロット %1/%2、コマンド %4 個中 %3 個をアップロード済み</translation>
    </message>
    <message>
        <source>interrupted: aborting, every magnet off</source>
        <translation>割り込み：中止してすべての磁石をオフにします</translation>
    </message>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>実測の平均 ± 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>実測（生データ）</translation>
    </message>
    <message>
        <source>plot file &apos;%1&apos; must end in .png or .pdf</source>
        <translation>グラフファイル &apos;%1&apos; の拡張子は .png または .pdf にしてください</translation>
    </message>
    <message>
        <source>no display: this command needs an X or Wayland display for OpenGL (for example run it under xvfb-run)</source>
        <translation>ディスプレイがありません：このコマンドは OpenGL 用に X または Wayland のディスプレイが必要です（例えば xvfb-run の下で実行してください）</translation>
    </message>
    <message>
        <source>Show an electromagnet coil&apos;s resistance, wire length, mass, power and time constant</source>
        <translation>電磁石コイルの抵抗、線長、質量、電力、時定数を表示</translation>
    </message>
    <message>
        <source>Least-squares fit of the effective permeability mu(I) = c0 + c1 I + ... to measured forces (CSV columns current_A, gap_mm, force_N, trial; force_N the magnitude), with residuals, compared with the physical core model. The air-core force comes from --method (default loops).</source>
        <translation>実効透磁率 mu(I) = c0 + c1 I + ... を実測の力（CSV 列 current_A, gap_mm, force_N, trial。force_N は大きさ）に最小二乗フィットし、残差とともに物理コアモデルと比較します。空芯の力は --method（既定 loops）で求めます。</translation>
    </message>
    <message>
        <source>Measured forces</source>
        <translation>実測の力</translation>
    </message>
    <message>
        <source>Degree of mu(I) (default 2)</source>
        <translation>mu(I) の次数（既定 2）</translation>
    </message>
    <message>
        <source>The fit (JSON; &apos;forces sweep --fit&apos; reads it)</source>
        <translation>フィット結果（JSON。&apos;forces sweep --fit&apos; が読み込みます）</translation>
    </message>
    <message>
        <source>Plot like the paper&apos;s force figure (.png or .pdf)</source>
        <translation>論文の力の図のようなグラフ (.png または .pdf)</translation>
    </message>
    <message>
        <source>forces calibrate takes one MEASURED.csv</source>
        <translation>forces calibrate には MEASURED.csv を 1 つ指定します</translation>
    </message>
    <message>
        <source>--degree &apos;%1&apos; is not a whole number of 0..6</source>
        <translation>--degree &apos;%1&apos; は 0..6 の整数ではありません</translation>
    </message>
    <message>
        <source>%1: %2 rows, %3 currents</source>
        <translation>%1：%2 行、電流 %3 種</translation>
    </message>
    <message>
        <source>mu(I) = %1</source>
        <translation>mu(I) = %1</translation>
    </message>
    <message>
        <source>Weighted least squares: each row by 1 / sigma_N^2, its stated uncertainty</source>
        <translation>重み付き最小二乗法: 各行を記載された不確かさにより 1 / sigma_N^2 で重み付け</translation>
    </message>
    <message>
        <source>mu(%1 A) = %2; rms residual %3 mN; R^2 = %4</source>
        <translation>mu(%1 A) = %2、残差 RMS %3 mN、R^2 = %4</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>Force vs current at %1 mm</source>
        <translation>%1 mm での力と電流の関係</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>電流 (A)</translation>
    </message>
    <message>
        <source>Force vs gap at %1 A</source>
        <translation>%1 A での力とギャップの関係</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>力 (mN)</translation>
    </message>
    <message>
        <source>fitted mu(I)</source>
        <translation>フィットした mu(I)</translation>
    </message>
    <message>
        <source>physical core model</source>
        <translation>物理コアモデル</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against the semi-analytic loop method at several elements per turn (air core, like polarities, 1 A). The paper used 10 per turn; 160 per turn on the paper&apos;s coil sums 16 billion pairs per gap and takes seconds.</source>
        <translation>論文のアンペール和と半解析ループ法を、1 巻きあたりの要素数を変えて比較します（空芯、同極性、1 A）。論文では 1 巻きあたり 10 要素を使用。論文のコイルで 1 巻きあたり 160 要素にすると、ギャップごとに 160 億ペアを合計するため数秒かかります。</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5,1,2,5,10,20)</source>
        <translation>ギャップ (mm)（既定 0.5,1,2,5,10,20）</translation>
    </message>
    <message>
        <source>Elements per turn (default 10,40,160)</source>
        <translation>1 巻きあたりの要素数（既定 10,40,160）</translation>
    </message>
    <message>
        <source>CSV output</source>
        <translation>CSV 出力</translation>
    </message>
    <message>
        <source>Plot of the error against elements per turn (.png or .pdf)</source>
        <translation>1 巻きあたりの要素数に対する誤差のグラフ (.png または .pdf)</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a list of whole numbers</source>
        <translation>--per-turn &apos;%1&apos; は整数のリストではありません</translation>
    </message>
    <message>
        <source>--per-turn %1: need whole numbers of 3 or more, at most 2 million elements per coil</source>
        <translation>--per-turn %1：3 以上の整数が必要で、コイルあたり最大 200 万要素です</translation>
    </message>
    <message>
        <source>gap_mm      loops_N</source>
        <translation>gap_mm      loops_N</translation>
    </message>
    <message>
        <source>   %1/turn: error</source>
        <translation>   %1/巻き：誤差</translation>
    </message>
    <message>
        <source>gap %1 mm</source>
        <translation>ギャップ %1 mm</translation>
    </message>
    <message>
        <source>(the paper: 10 elements per turn)</source>
        <translation>（論文：1 巻きあたり 10 要素）</translation>
    </message>
    <message>
        <source>Ampere sum against the loop method</source>
        <translation>アンペール和とループ法の比較</translation>
    </message>
    <message>
        <source>elements per turn</source>
        <translation>1 巻きあたりの要素数</translation>
    </message>
    <message>
        <source>|error| (%)</source>
        <translation>|誤差| (%)</translation>
    </message>
    <message>
        <source>the paper: 10 per turn</source>
        <translation>論文：1 巻きあたり 10</translation>
    </message>
    <message>
        <source>Random seed (default 1)</source>
        <translation>乱数シード（既定 1）</translation>
    </message>
    <message>
        <source>Relative noise SD (default 0.03)</source>
        <translation>相対ノイズ SD（既定 0.03）</translation>
    </message>
    <message>
        <source>Absolute noise SD in N (default 2e-5)</source>
        <translation>絶対ノイズ SD (N)（既定 2e-5）</translation>
    </message>
    <message>
        <source>--seed, --noise and --floor take non-negative numbers</source>
        <translation>--seed、--noise、--floor には負でない数を指定してください</translation>
    </message>
    <message>
        <source>forces synthesize needs --out FILE</source>
        <translation>forces synthesize には --out FILE が必要です</translation>
    </message>
    <message>
        <source>Wrote %1 (synthetic)</source>
        <translation>%1 を書き出しました（合成データ）</translation>
    </message>
    <message>
        <source>Simulate a script&apos;s maneuvers physically (ODE, magnet forces) and report the outcome</source>
        <translation>スクリプトのマニューバを物理的にシミュレート（ODE、磁石の力）し、結果を報告</translation>
    </message>
    <message>
        <source>Monte Carlo, %1: %2 trials per maneuver type, misalignment up to %3 mm, current x %4</source>
        <translation>モンテカルロ、%1：マニューバの種類ごとに %2 試行、位置ずれ最大 %3 mm、電流 x %4</translation>
    </message>
    <message>
        <source>%1/%2 caught (%3 %)</source>
        <translation>%1/%2 捕捉（%3 %）</translation>
    </message>
    <message>
        <source>Simulates a script&apos;s maneuvers physically (ODE rigid bodies driven by the magnet forces of the force model, switched by the phase schedule) and reports per maneuver whether the cube was caught, or why not, and how long it took. Exit code 3 when a maneuver fails.</source>
        <translation>スクリプトのマニューバを物理的にシミュレートし（力モデルの磁石の力で駆動され、フェーズのスケジュールで切り替わる ODE 剛体）、マニューバごとにキューブが捕捉されたか、されなかった場合はその理由と所要時間を報告します。マニューバが失敗した場合の終了コードは 3 です。</translation>
    </message>
    <message>
        <source>Script (.json)</source>
        <translation>スクリプト (.json)</translation>
    </message>
    <message>
        <source>Simulate only step K (1-based)</source>
        <translation>ステップ K のみシミュレート（1 始まり）</translation>
    </message>
    <message>
        <source>Simulate every step (the default)</source>
        <translation>すべてのステップをシミュレート（既定）</translation>
    </message>
    <message>
        <source>Environment: microgravity, airtable or gravity (default microgravity)</source>
        <translation>環境：microgravity、airtable または gravity（既定 microgravity）</translation>
    </message>
    <message>
        <source>Cubes not in a maneuver: free, anchored or auto (free up to 3 cubes; default)</source>
        <translation>マニューバに関わらないキューブ：free、anchored または auto（3 キューブまで free、既定）</translation>
    </message>
    <message>
        <source>Write the telemetry as CSV</source>
        <translation>テレメトリを CSV として書き出す</translation>
    </message>
    <message>
        <source>Plot hinge angle over time (.png or .pdf)</source>
        <translation>ヒンジ角の時間変化のグラフ (.png または .pdf)</translation>
    </message>
    <message>
        <source>Monte Carlo success rates with N trials per maneuver type</source>
        <translation>マニューバの種類ごとに N 試行でのモンテカルロ成功率</translation>
    </message>
    <message>
        <source>Largest magnet misalignment, mm (default 0.6; --margins)</source>
        <translation>磁石の最大位置ずれ、mm（既定 0.6、--margins 用）</translation>
    </message>
    <message>
        <source>Scale every magnet current (default 1)</source>
        <translation>すべての磁石電流の倍率（既定 1）</translation>
    </message>
    <message>
        <source>Also run the 2-link pendulum model and compare angles</source>
        <translation>2 リンク振り子モデルも実行して角度を比較</translation>
    </message>
    <message>
        <source>--env &apos;%1&apos; is not microgravity, airtable or gravity</source>
        <translation>--env &apos;%1&apos; は microgravity、airtable、gravity のいずれでもありません</translation>
    </message>
    <message>
        <source>--structure &apos;%1&apos; is not free, anchored or auto</source>
        <translation>--structure &apos;%1&apos; は free、anchored、auto のいずれでもありません</translation>
    </message>
    <message>
        <source>--current-scale &apos;%1&apos; is not a number from 0 to 2</source>
        <translation>--current-scale &apos;%1&apos; は 0 から 2 までの数ではありません</translation>
    </message>
    <message>
        <source>--launch-pulse &apos;%1&apos; is not a duration in seconds (0 to 10)</source>
        <translation>--launch-pulse &apos;%1&apos; は秒単位の時間（0 から 10）ではありません</translation>
    </message>
    <message>
        <source>--margins &apos;%1&apos; is not a number of trials (1 to 100000)</source>
        <translation>--margins &apos;%1&apos; は試行回数（1 から 100000）ではありません</translation>
    </message>
    <message>
        <source>--misalignment-mm &apos;%1&apos; is not a length from 0 to 5 mm</source>
        <translation>--misalignment-mm &apos;%1&apos; は 0 から 5 mm の長さではありません</translation>
    </message>
    <message>
        <source>simulate takes one FILE, or --paper-table or --margins N (see &apos;evmc simulate --help&apos;)</source>
        <translation>simulate には FILE を 1 つ、または --paper-table か --margins N を指定します（&apos;evmc simulate --help&apos; を参照）</translation>
    </message>
    <message>
        <source>--step and --all exclude each other</source>
        <translation>--step と --all は同時に指定できません</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step of %2 (1 to %3)</source>
        <translation>--step &apos;%1&apos; は %2 のステップ（1 から %3）ではありません</translation>
    </message>
    <message>
        <source>%1: %2 cubes, %3, %4 step(s) simulated</source>
        <translation>%1：キューブ %2 個、%3、%4 ステップをシミュレート</translation>
    </message>
    <message>
        <source>step %1: cube %2 %3: %4</source>
        <translation>ステップ %1：キューブ %2 %3：%4</translation>
    </message>
    <message>
        <source>caught at %1 s (swing %2 s, arrived at %3 deg/s)</source>
        <translation>%1 s で捕捉（スイング %2 s、到達時 %3 °/s）</translation>
    </message>
    <message>
        <source>%1 s simulated in %2 s (real-time factor %3)</source>
        <translation>%1 s 分を %2 s でシミュレート（実時間係数 %3）</translation>
    </message>
    <message>
        <source>pendulum: %1</source>
        <translation>振り子：%1</translation>
    </message>
    <message>
        <source>2-link pendulum: arrives at %1 s (ODE %2 s); angle RMS difference %3 deg over %4 samples</source>
        <translation>2 リンク振り子：%1 s で到達（ODE %2 s）、角度の RMS 差 %3°（%4 サンプル）</translation>
    </message>
    <message>
        <source>Hinge angle: %1</source>
        <translation>ヒンジ角：%1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>ヒンジ角 (度)</translation>
    </message>
    <message>
        <source>Plan maneuvers from a start shape to a target shape (or a SpOC-3 problem)</source>
        <translation>開始形状から目標形状へのマニューバを計画（または SpOC-3 の問題）</translation>
    </message>
    <message>
        <source>--elements &apos;%1&apos; is not a whole number of 3 to 2,000,000</source>
        <translation>--elements &apos;%1&apos; は 3 から 2,000,000 までの整数ではありません</translation>
    </message>
    <message>
        <source>Measurements to draw on the plot (CSV as for calibrate; rows at --current)</source>
        <translation>グラフに描く実測値（calibrate と同じ CSV、--current の行）</translation>
    </message>
    <message>
        <source>note: %1 has no rows at %2 A</source>
        <translation>注：%1 に %2 A の行がありません</translation>
    </message>
    <message>
        <source>force (mN; measured: magnitude)</source>
        <translation>力（mN、実測：大きさ）</translation>
    </message>
    <message>
        <source>reached the target</source>
        <translation>目標に到達</translation>
    </message>
    <message>
        <source>stopped at the move cap</source>
        <translation>移動上限で停止</translation>
    </message>
    <message>
        <source>stuck: found no legal way on</source>
        <translation>行き詰まり：次に進む合法な手が見つかりません</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>不正な入力</translation>
    </message>
    <message>
        <source>Target placed at translation %1</source>
        <translation>目標を平行移動 %1 の位置に配置</translation>
    </message>
    <message>
        <source>Parallel: %1 rounds for %2 maneuvers (at most %3 at once); %4 radio messages at 20 ms; %5 s one by one, %6 s in rounds</source>
        <translation>並列：マニューバ %2 個を %1 ラウンドで（同時に最大 %3 個）、20 ms の無線メッセージ %4 個、1 つずつなら %5 s、ラウンドなら %6 s</translation>
    </message>
    <message>
        <source>Plans maneuvers from a start configuration to a target shape with the same number of cubes. Every maneuver is legal under the motion rules and the cubes stay face-connected. The plan is written as a script. Exit code 0 when the plan reaches the target, 3 when it stops short (the script is still written and the overlap reported).</source>
        <translation>開始構成から、キューブ数が同じ目標形状へのマニューバを計画します。すべてのマニューバは動作規則上合法で、キューブは面で連結したままです。計画はスクリプトとして書き出されます。終了コードは計画が目標に到達した場合 0、途中で止まった場合 3 です（その場合もスクリプトは書き出され、重なりが報告されます）。</translation>
    </message>
    <message>
        <source>Start shape or script (its initial cubes)</source>
        <translation>開始形状またはスクリプト（その初期キューブ）</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>目標形状</translation>
    </message>
    <message>
        <source>Place the target where it overlaps the start most</source>
        <translation>開始形状と最も重なる位置に目標を配置</translation>
    </message>
    <message>
        <source>A target cell needs a cube of its type</source>
        <translation>目標セルにはその種類のキューブが必要</translation>
    </message>
    <message>
        <source>At most N maneuvers</source>
        <translation>マニューバは最大 N 個</translation>
    </message>
    <message>
        <source>Write the plan as a script to FILE</source>
        <translation>計画をスクリプトとして FILE に書き出す</translation>
    </message>
    <message>
        <source>Plan a SpOC-3 problem (DIR with initial.csv, target.csv)</source>
        <translation>SpOC-3 の問題を計画（initial.csv、target.csv を含む DIR）</translation>
    </message>
    <message>
        <source>Write SpOC-3&apos;s decision vector to FILE</source>
        <translation>SpOC-3 の決定ベクトルを FILE に書き出す</translation>
    </message>
    <message>
        <source>plan takes no positional arguments (see &apos;evmc plan --help&apos;)</source>
        <translation>plan は位置引数を取りません（&apos;evmc plan --help&apos; を参照）</translation>
    </message>
    <message>
        <source>plan needs --out PLAN.json</source>
        <translation>plan には --out PLAN.json が必要です</translation>
    </message>
    <message>
        <source>--cap &apos;%1&apos; is not a positive whole number</source>
        <translation>--cap &apos;%1&apos; は正の整数ではありません</translation>
    </message>
    <message>
        <source>--spoc3 replaces --from and --to</source>
        <translation>--spoc3 は --from と --to の代わりになります</translation>
    </message>
    <message>
        <source>cannot read the SpOC-3 problem in %1</source>
        <translation>%1 の SpOC-3 の問題を読み込めません</translation>
    </message>
    <message>
        <source>--chromosome needs --spoc3</source>
        <translation>--chromosome には --spoc3 が必要です</translation>
    </message>
    <message>
        <source>plan needs --from A and --to B, or --spoc3 DIR</source>
        <translation>plan には --from A と --to B、または --spoc3 DIR が必要です</translation>
    </message>
    <message>
        <source>processor time: %1 ms per frame (all threads)</source>
        <translation>プロセッサ時間：1 フレーム %1 ms（全スレッド）</translation>
    </message>
    <message>
        <source>--plot %1: the file must end in .png or .pdf</source>
        <translation>--plot %1：ファイルの拡張子は .png または .pdf にしてください</translation>
    </message>
    <message>
        <source>step %1 (cube %2): %3</source>
        <translation>ステップ %1（キューブ %2）：%3</translation>
    </message>
    <message>
        <source>Air table: linear air drag per cube, N s/m (default 0)</source>
        <translation>エアテーブル：キューブあたりの線形空気抵抗、N s/m（既定 0）</translation>
    </message>
    <message>
        <source>--air-drag &apos;%1&apos; is not a drag coefficient from 0 to 10 N s/m</source>
        <translation>--air-drag &apos;%1&apos; は 0 から 10 N s/m の抵抗係数ではありません</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: %1</source>
        <translation>論文の質点モデル：%1</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: arrives at %1 s</source>
        <translation>論文の質点モデル：%1 s で到達</translation>
    </message>
    <message>
        <source>%1 has no maneuvers to simulate (a shape, not a script)</source>
        <translation>%1 にはシミュレートするマニューバがありません（スクリプトではなく形状です）</translation>
    </message>
    <message>
        <source>--time &apos;%1&apos; is not a number of seconds between 0 and 86400</source>
        <translation>--time &apos;%1&apos; は 0 から 86400 までの秒数ではありません</translation>
    </message>
    <message>
        <source>block (default, a solid block), plate (one layer) or tree (random, every cube seen).</source>
        <translation>block（既定、中実のブロック）、plate（1層）、tree（ランダム、すべてのキューブが見える）。</translation>
    </message>
    <message>
        <source>Usage: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</source>
        <translation>使い方: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</translation>
    </message>
    <message>
        <source>Times the renderer on N cubes, one of them turning as in an animation, and prints milliseconds per frame (needs a display, e.g. xvfb-run).</source>
        <translation>N 個のキューブ（うち 1 個がアニメーションのように回転）でレンダラーを計測し、1 フレームあたりのミリ秒を表示します（ディスプレイが必要、例: xvfb-run）。</translation>
    </message>
    <message>
        <source>--shape &apos;%1&apos; is none of block, plate, tree</source>
        <translation>--shape &apos;%1&apos; は block、plate、tree のいずれでもありません</translation>
    </message>
    <message>
        <source>%1 cubes (%2, %3 drawn), %4, %5 frames at %6x%7 on %8: %9 ms per frame (%10 frames per second)</source>
        <translation>%1 個のキューブ（%2、%3 個描画）、%4、%6x%7 で %5 フレーム、%8 上: 1 フレーム %9 ms（毎秒 %10 フレーム）</translation>
    </message>
    <message>
        <source>%1 triangles in %2 draw calls per frame</source>
        <translation>1 フレームあたり %2 回の描画呼び出しで %1 個の三角形</translation>
    </message>
    <message>
        <source>%1: the gap %2 mm is out of range (above 0, up to %3 mm)</source>
        <translation>%1: ギャップ %2 mm は範囲外です（0 より大きく %3 mm 以下）</translation>
    </message>
    <message>
        <source>%1: the current %2 A is out of range (-%3 to %3 A)</source>
        <translation>%1: 電流 %2 A は範囲外です（-%3〜%3 A）</translation>
    </message>
    <message>
        <source>the computation gave a value that is not a finite number; nothing was written</source>
        <translation>計算結果に有限でない値が含まれました。何も書き込んでいません</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: %4 is out of range (at most 1e9 either way)</source>
        <translation>%1:%2:%3: coefficients: %4 は範囲外です（絶対値 1e9 以下）</translation>
    </message>
    <message>
        <source>%1: %2 coefficients; a fit has at most 7 (degree 6)</source>
        <translation>%1: 係数が %2 個あります。フィットの係数は最大 7 個（6 次）です</translation>
    </message>
    <message>
        <source>--mu &apos;%1&apos; is not a number above 0, up to 1e6</source>
        <translation>--mu &apos;%1&apos; は 0 より大きく 1e6 以下の数ではありません</translation>
    </message>
    <message>
        <source>Plan: %1; %2 maneuvers (%3 pivots, %4 traversals); %5 of %6 cubes on the target (%7 %); %8 s processor time, %9 s wall clock (%10)</source>
        <translation>計画: %1、%2 手 (ピボット %3、トラバース %4)、%6 個中 %5 個のキューブが目標上 (%7 %)、プロセッサ時間 %8 秒、経過時間 %9 秒 (%10)</translation>
    </message>
    <message>
        <source>Shortened from %1 maneuvers, the first complete plan</source>
        <translation>最初の完全な計画 (%1 手) から短縮</translation>
    </message>
    <message>
        <source>short: the commands and -1; full: padded with -1 to the evaluator&apos;s 2 x cap + 1 entries (default short)</source>
        <translation>short: コマンドと -1、full: 評価器の 2 x 上限 + 1 個まで -1 で埋める (既定は short)</translation>
    </message>
    <message>
        <source>The whole budget in processor seconds, building the plan and shortening it (default 20; 240 with --spoc3)</source>
        <translation>計画の構築と短縮を合わせた全予算 (プロセッサ秒、既定 20、--spoc3 では 240)</translation>
    </message>
    <message>
        <source>Seed of the planner&apos;s random choices (default 1); attempts still stop on processor time, so plans can differ a little between runs</source>
        <translation>プランナーの乱択のシード (既定 1)。試行はプロセッサ時間で打ち切られるため、実行ごとに計画がわずかに異なることがあります</translation>
    </message>
    <message>
        <source>--seed &apos;%1&apos; is not a positive whole number</source>
        <translation>--seed &apos;%1&apos; は正の整数ではありません</translation>
    </message>
    <message>
        <source>--chromosome-format &apos;%1&apos; is not short or full</source>
        <translation>--chromosome-format &apos;%1&apos; は short でも full でもありません</translation>
    </message>
    <message>
        <source>--chromosome-format needs --chromosome</source>
        <translation>--chromosome-format には --chromosome が必要です</translation>
    </message>
    <message>
        <source>the command cap of SpOC-3 problem &apos;%1&apos; is not known (no problem.json): give --cap N</source>
        <translation>SpOC-3 問題 &apos;%1&apos; のコマンド上限が不明です (problem.json がありません): --cap N を指定してください</translation>
    </message>
    <message>
        <source>--from %1, --to %2</source>
        <translation>--from %1, --to %2</translation>
    </message>
    <message>
        <source>SpOC-3 %1: %2 of %3 commands, %4 of %5 cubes placed; %6 score %7, fitness %8</source>
        <translation>SpOC-3 %1: コマンド %3 中 %2、キューブ %5 中 %4 個配置、%6 スコア %7、適応度 %8</translation>
    </message>
    <message>
        <source>official</source>
        <translation>公式</translation>
    </message>
    <message>
        <source>unofficial (no problem.json)</source>
        <translation>非公式 (problem.json なし)</translation>
    </message>
    <message>
        <source>cannot draw the image %1</source>
        <translation>画像 %1 を描画できません</translation>
    </message>
    <message>
        <source>The paper&apos;s cases on schedules of the paper&apos;s lengths (the paper&apos;s numbers: 1.53 s, 1.03 s, 1.13 s are its programmed schedules, not measured swings; the split into launch, travel and catch is core&apos;s default proportions, not the paper&apos;s). What the physics says of them:</source>
        <translation>論文の長さのスケジュールでの論文のケース（論文の数値：1.53 s、1.03 s、1.13 s はプログラムされたスケジュールの長さであり、測定された回転時間ではない。起動・移動・捕捉への配分は core の既定の比率であり、論文のものではない）。物理モデルの結果：</translation>
    </message>
    <message>
        <source>core: the paper&apos;s mu = 874 at every current</source>
        <translation>コア：論文の mu = 874（全電流で一定）</translation>
    </message>
    <message>
        <source>core: physical model (demagnetized, saturating rod; nothing fitted)</source>
        <translation>コア：物理モデル（反磁界・飽和を含むロッド、フィットなし）</translation>
    </message>
    <message>
        <source>swing: launch to the faces meeting; caught: launch to the catch bond; spare: schedule left after the catch; min launch / min travel: shortest phase that still catches (bisection, 1 ms), the others as scheduled.</source>
        <translation>回転：起動から面の接触まで。捕捉：起動から捕捉結合まで。余裕：捕捉後に残るスケジュール。最短起動／最短移動：まだ捕捉できる最短のフェーズ（二分法、1 ms）、他はスケジュール通り。</translation>
    </message>
    <message>
        <source>%1 of %2 cases caught on the paper&apos;s schedules.</source>
        <translation>論文のスケジュールで %2 件中 %1 件を捕捉。</translation>
    </message>
    <message>
        <source>Launching pulse, s (default: the script&apos;s launch phase)</source>
        <translation>起動パルス、s（既定：スクリプトの起動フェーズ）</translation>
    </message>
    <message>
        <source>Integration step, s (default 0.0002)</source>
        <translation>積分ステップ、s（既定 0.0002）</translation>
    </message>
    <message>
        <source>Force law: mu (the paper&apos;s mu = 874 at every current, default) or physical (saturating core)</source>
        <translation>力の法則：mu（論文の mu = 874 を全電流で使用、既定）または physical（飽和するコア）</translation>
    </message>
    <message>
        <source>--dt &apos;%1&apos; is not a step from 0.000001 to 0.005 s</source>
        <translation>--dt &apos;%1&apos; は 0.000001〜0.005 s のステップではありません</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu or physical</source>
        <translation>--core &apos;%1&apos; は mu でも physical でもありません</translation>
    </message>
    <message>
        <source>%1 has %2 cubes; simulate handles at most %3</source>
        <translation>%1 には %2 個のキューブがあります。simulate が扱えるのは最大 %3 個です</translation>
    </message>
    <message>
        <source>Streams a script&apos;s timed magnet commands to the EVMC transmitter over a serial port (or a pseudo-terminal such as evmc-txemu&apos;s). It waits for the transmitter to answer (a Nano resets when its port opens), uploads the schedule as the transmitter&apos;s queue allows, arms it and, with --trigger, starts it; otherwise the transmitter&apos;s button starts it. Ctrl-C aborts: every magnet off. When the link fails (no answer, damaged or lost bytes) it writes ABORT before closing the port. Exit code 0 when the schedule ran to its end, 3 when the link failed or the run was stopped (aborted, the transmitter&apos;s radio failed, or the transmitter stopped hearing the host).</source>
        <translation>スクリプトの時刻指定された磁石コマンドを、シリアルポート（または evmc-txemu のような疑似端末）経由で EVMC 送信機に送ります。送信機の応答を待ち（Nano はポートを開くとリセットされます）、送信機のキューが許す範囲でスケジュールをアップロードし、アームして、--trigger があれば開始します。ない場合は送信機のボタンで開始します。Ctrl-C で中止：すべての磁石をオフにします。リンクが失敗した場合（無応答、破損または欠落したバイト）、ポートを閉じる前に ABORT を書き込みます。スケジュールが最後まで実行されれば終了コード 0、リンクが失敗したか実行が停止された場合（中止、送信機の無線故障、または送信機がホストを受信できなくなった）は 3。</translation>
    </message>
    <message>
        <source>wrote ABORT %1 times before closing the port (unconfirmed; without the host the transmitter stops a run by itself after 1 s)</source>
        <translation>ポートを閉じる前に ABORT を %1 回書き込みました（未確認。ホストがいなければ送信機は 1 秒後に自ら実行を停止します）</translation>
    </message>
    <message>
        <source>Link: %1 frames sent, %2 sent again (%3 reported damaged by the transmitter, %4 unanswered), %5 acks, %6 naks, %7 damaged answers received, last round trip %8 ms.</source>
        <translation>リンク：%1 フレーム送信、%2 再送（送信機が破損と報告 %3、無応答 %4）、ACK %5、NAK %6、破損した応答の受信 %7、最後の往復時間 %8 ms。</translation>
    </message>
    <message>
        <source>cannot draw the plot &apos;%1&apos;</source>
        <translation>グラフ &apos;%1&apos; を描画できません</translation>
    </message>
    <message>
        <source>current_A  mu(per-current LSQ)  mu(I) fit  physical core (equivalent mu at %1 mm)</source>
        <translation>current_A  mu(電流ごとの最小二乗)  mu(I) フィット  物理コア (%1 mm での等価 mu)</translation>
    </message>
    <message>
        <source>Writes SYNTHETIC force measurements (not measured: the paper publishes none) for trying &apos;forces calibrate&apos;: the paper&apos;s two experiments, 5 trials each, from the saturating physical core model, with Gaussian noise.</source>
        <translation>&apos;forces calibrate&apos; を試すための合成の力測定値 (測定値ではありません。論文は公開していません) を書き出します: 論文の 2 つの実験、各 5 回、飽和する物理コアモデルから、ガウスノイズ付き。</translation>
    </message>
    <message>
        <source>Force law: the calibrated mu(I) of a fit.json written by &apos;evmc forces calibrate&apos; (instead of --core)</source>
        <translation>力の法則: &apos;evmc forces calibrate&apos; が書いた fit.json の較正済み mu(I) (--core の代わり)</translation>
    </message>
    <message>
        <source>give --core or --fit, not both</source>
        <translation>--core か --fit のどちらか一方を指定してください</translation>
    </message>
    <message>
        <source>Lower bound: not computed (more than %1 cubes of one type to match)</source>
        <translation>下限: 計算していません(同じ種類のキューブが %1 個を超えています)</translation>
    </message>
    <message>
        <source>Lower bound: %1 maneuvers (each cube matched to a target cell, at least max(Linf, ceil(L1/2)) maneuvers each); the plan has %2 times that</source>
        <translation>下限: %1 回の操作(各キューブを目標セルに割り当て、それぞれ最低 max(Linf, ceil(L1/2)) 回);計画はその %2 倍です</translation>
    </message>
    <message>
        <source>Also report how many maneuvers could run in parallel, and a lower bound on the maneuvers</source>
        <translation>並列に実行できる操作の数と、操作数の下限も表示する</translation>
    </message>
    <message>
        <source>Electromagnet forces: sweep, calibrate, convergence, phase-sweep, table, synthesize</source>
        <translation>電磁石の力：sweep、calibrate、convergence、phase-sweep、table、synthesize</translation>
    </message>
    <message>
        <source>the paper&apos;s Ampere sum against where the second helix starts (0 to 360 degrees)</source>
        <translation>2 本目のヘリックスの始点（0〜360 度）に対する論文のアンペール和</translation>
    </message>
    <message>
        <source>The paper&apos;s discretized Ampere sum at one gap as the start of coil 2&apos;s helix turns about its axis from 0 to 360 degrees, against the loop method (the converged reference, which does not depend on it). Both coils at --current, like polarities; force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>コイル 2 のヘリックスの始点を軸の周りに 0〜360 度回したときの、1 つのギャップでの論文の離散化アンペール和を、ループ法（始点に依存しない収束した基準）と比較します。両コイルとも --current、同極性。force_N はコイル 1 からコイル 2 への線に沿った成分で、正は反発です。</translation>
    </message>
    <message>
        <source>Gap in mm (default 0.5)</source>
        <translation>ギャップ (mm)（既定 0.5）</translation>
    </message>
    <message>
        <source>Ampere elements per turn (default 10, the paper&apos;s)</source>
        <translation>1 巻きあたりのアンペール要素数（既定 10、論文の値）</translation>
    </message>
    <message>
        <source>Steps from 0 to 360 degrees (default 36: every 10 degrees)</source>
        <translation>0〜360 度の刻み数（既定 36：10 度ごと）</translation>
    </message>
    <message>
        <source>Plot of force against the helix phase (.png or .pdf)</source>
        <translation>力とヘリックス位相の関係のグラフ (.png または .pdf)</translation>
    </message>
    <message>
        <source>--core physical has no Ampere sum (it always uses the loop method); give mu or air</source>
        <translation>--core physical にはアンペール和がありません（常にループ法を使います）。mu または air を指定してください</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not a number of millimetres</source>
        <translation>--gap &apos;%1&apos; はミリメートル数ではありません</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a whole number of 3 to %2 (at most 2 million elements per coil of %3 turns)</source>
        <translation>--per-turn &apos;%1&apos; は 3〜%2 の整数ではありません（%3 巻きのコイルあたり最大 200 万要素）</translation>
    </message>
    <message>
        <source>--steps &apos;%1&apos; is not a whole number of 2 to 3600</source>
        <translation>--steps &apos;%1&apos; は 2〜3600 の整数ではありません</translation>
    </message>
    <message>
        <source>the loop method&apos;s force is 0 at these settings: no percentage to give</source>
        <translation>この設定ではループ法の力が 0 なので、百分率を出せません</translation>
    </message>
    <message>
        <source>%1 per turn (the paper&apos;s)</source>
        <translation>1 巻きあたり %1（論文の値）</translation>
    </message>
    <message>
        <source>%1 per turn</source>
        <translation>1 巻きあたり %1</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum, %1 (%2 elements per coil); %3, gap %4 mm, %5 A, core %6</source>
        <translation>論文のアンペール和、%1（コイルあたり %2 要素）；%3、ギャップ %4 mm、%5 A、コア %6</translation>
    </message>
    <message>
        <source>Loop method (the converged reference): %1 N</source>
        <translation>ループ法（収束した基準）：%1 N</translation>
    </message>
    <message>
        <source>phase_deg    ampere_N   % of loops</source>
        <translation>phase_deg    ampere_N   loops 比 %</translation>
    </message>
    <message>
        <source>%1 % (at %2 degrees) to %3 % (at %4 degrees) of the loop method&apos;s force</source>
        <translation>ループ法の力の %1 %（%2 度）から %3 %（%4 度）</translation>
    </message>
    <message>
        <source>Over %1 phases: %2; mean %3 %</source>
        <translation>%1 個の位相で：%2；平均 %3 %</translation>
    </message>
    <message>
        <source>%1 Ampere sums in %2 s</source>
        <translation>アンペール和 %1 回を %2 秒で計算</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against where coil 2&apos;s helix starts (%1, gap %2 mm, %3 A, core %4)</source>
        <translation>コイル 2 のヘリックス始点に対する論文のアンペール和（%1、ギャップ %2 mm、%3 A、コア %4）</translation>
    </message>
    <message>
        <source>start of coil 2&apos;s helix (degrees)</source>
        <translation>コイル 2 のヘリックス始点（度）</translation>
    </message>
    <message>
        <source>Ampere sum, %1: %2 % to %3 %</source>
        <translation>アンペール和、%1：%2 %〜%3 %</translation>
    </message>
    <message>
        <source>loop method (converged reference, 100 %)</source>
        <translation>ループ法（収束した基準、100 %）</translation>
    </message>
    <message>
        <source>core: the calibrated mu(I) of %1</source>
        <translation>コア：%1 の校正済み mu(I)</translation>
    </message>
    <message>
        <source>Simulate the paper&apos;s cases on its schedules: swing, catch, time to spare, shortest phases (the paper&apos;s mu and the physical core; with --fit also the calibrated mu(I))</source>
        <translation>論文のケースをそのスケジュールでシミュレート：回転、捕捉、余裕時間、最短フェーズ（論文の mu と物理コア。--fit で校正済み mu(I) も）</translation>
    </message>
    <message>
        <source>--current-scale %1 drives the magnets at %2 A; %3 is known up to %4 A only (beyond it the force would grow with I^2, as a saturating core does not)</source>
        <translation>--current-scale %1 では磁石に %2 A が流れます。%3 は %4 A までしか分かりません（それを超えると力が I^2 で増えることになり、飽和するコアはそうなりません）</translation>
    </message>
    <message>
        <source>the calibrated mu(I)</source>
        <translation>校正済み mu(I)</translation>
    </message>
    <message>
        <source>the physical core</source>
        <translation>物理コア</translation>
    </message>
    <message>
        <source>case</source>
        <translation>ケース</translation>
    </message>
    <message>
        <source>schedule s</source>
        <translation>スケジュール s</translation>
    </message>
    <message>
        <source>swing s</source>
        <translation>回転 s</translation>
    </message>
    <message>
        <source>caught s</source>
        <translation>捕捉 s</translation>
    </message>
    <message>
        <source>spare s</source>
        <translation>余裕 s</translation>
    </message>
    <message>
        <source>peak deg/s</source>
        <translation>最大 deg/s</translation>
    </message>
    <message>
        <source>impact deg/s</source>
        <translation>衝突 deg/s</translation>
    </message>
    <message>
        <source>impact mm/s</source>
        <translation>衝突 mm/s</translation>
    </message>
    <message>
        <source>min launch s</source>
        <translation>最短起動 s</translation>
    </message>
    <message>
        <source>min travel s</source>
        <translation>最短移動 s</translation>
    </message>
    <message>
        <source>result</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>Of the difference: %1 maneuvers from which cube goes to which cell (the same bound from each cube&apos;s start to where the plan ends it: %2), %3 from the ways (the plan&apos;s maneuvers beyond that bound)</source>
        <translation>差のうち：%1 回はどのキューブをどのセルへ送るかの選択による（各キューブの開始位置から計画が終える位置までの同じ下界：%2）、%3 回は経路による（その下界を超える計画の操作）</translation>
    </message>
</context>
<context>
    <name>evmc::app::link::Text</name>
    <message>
        <source>message slot %1 ms is outside %2..255 ms</source>
        <translation>メッセージスロット %1 ms が %2..255 ms の範囲外です</translation>
    </message>
    <message>
        <source>step %1 starts after slot 65535 (%2 s at %3 ms per slot): the schedule is too long</source>
        <translation>ステップ %1 がスロット 65535 より後に始まります（%2 s、スロットあたり %3 ms）：スケジュールが長すぎます</translation>
    </message>
    <message>
        <source>step %1 of the script is illegal; only complete scripts are sent</source>
        <translation>スクリプトのステップ %1 は不正です。完全なスクリプトだけが送信されます</translation>
    </message>
    <message>
        <source>cube IDs above 511 cannot be addressed by the 16-bit command: %1</source>
        <translation>511 を超えるキューブ ID は 16 ビットのコマンドで指定できません：%1</translation>
    </message>
    <message>
        <source>there is no step %1 (the script has %2)</source>
        <translation>ステップ %1 はありません（スクリプトのステップ数は %2）</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 を開けません：%2</translation>
    </message>
    <message>
        <source>%1: DTR cannot be set (%2); carrying on without it</source>
        <translation>%1：DTR を設定できません (%2)。DTR なしで続行します</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>the frame arrived damaged</source>
        <translation>フレームが破損して届きました</translation>
    </message>
    <message>
        <source>unknown message type</source>
        <translation>不明なメッセージ種別</translation>
    </message>
    <message>
        <source>malformed payload</source>
        <translation>不正な形式のペイロード</translation>
    </message>
    <message>
        <source>not allowed in the transmitter&apos;s present state</source>
        <translation>送信機の現在の状態では許可されていません</translation>
    </message>
    <message>
        <source>queue full</source>
        <translation>キューが満杯</translation>
    </message>
    <message>
        <source>reason %1</source>
        <translation>理由 %1</translation>
    </message>
    <message>
        <source>lost the port: %1</source>
        <translation>ポートを失いました：%1</translation>
    </message>
    <message>
        <source>opened %1; waiting for the transmitter to answer</source>
        <translation>%1 を開きました。送信機の応答を待っています</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>%1 を閉じました</translation>
    </message>
    <message>
        <source>the link was closed</source>
        <translation>リンクが閉じられました</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>エラー：%1</translation>
    </message>
    <message>
        <source>cannot write to %1: %2</source>
        <translation>%1 に書き込めません：%2</translation>
    </message>
    <message>
        <source> (ahead of the queue)</source>
        <translation> （キューより優先）</translation>
    </message>
    <message>
        <source>a schedule is already running</source>
        <translation>スケジュールはすでに実行中です</translation>
    </message>
    <message>
        <source>the transmitter is not connected</source>
        <translation>送信機が接続されていません</translation>
    </message>
    <message>
        <source>the schedule has no commands</source>
        <translation>スケジュールにコマンドがありません</translation>
    </message>
    <message>
        <source>damaged frame received (error %1), dropped</source>
        <translation>破損したフレームを受信しました（エラー %1）。破棄しました</translation>
    </message>
    <message>
        <source>transmitter answered after %1 ms</source>
        <translation>送信機が %1 ms 後に応答しました</translation>
    </message>
    <message>
        <source>aborted: every magnet switched off</source>
        <translation>中止：すべての磁石をオフにしました</translation>
    </message>
    <message>
        <source>the transmitter refused %1: %2</source>
        <translation>送信機が %1 を拒否しました：%2</translation>
    </message>
    <message>
        <source>schedule completed: %1 commands in %2 slots</source>
        <translation>スケジュール完了：%2 スロットで %1 個のコマンド</translation>
    </message>
    <message>
        <source>%1 does not take data: %2 bytes waiting for %3 ms</source>
        <translation>%1 がデータを受け付けません：%2 バイトが %3 ms 待機中</translation>
    </message>
    <message>
        <source>no answer from the transmitter on %1 within %2 s</source>
        <translation>%1 の送信機から %2 s 以内に応答がありません</translation>
    </message>
    <message>
        <source>the transmitter does not answer (%1 sent %2 times, no reply)</source>
        <translation>送信機が応答しません（%1 を %2 回送信、応答なし）</translation>
    </message>
    <message>
        <source>%1 went away (unplugged, or its other end closed): %2</source>
        <translation>%1 が失われました（抜かれたか、相手側が閉じられました）：%2</translation>
    </message>
    <message>
        <source>cannot open %1: permission denied. Add your user to the group &apos;%2&apos; (sudo usermod -aG %2 $USER), then log out and in again</source>
        <translation>%1 を開けません：アクセスが拒否されました。ユーザーをグループ「%2」に追加し（sudo usermod -aG %2 $USER）、ログアウトして再ログインしてください</translation>
    </message>
    <message>
        <source>cannot open %1: %2 (is it open in another program, such as a serial monitor?)</source>
        <translation>%1 を開けません：%2（シリアルモニターなど、別のプログラムで開かれていませんか？）</translation>
    </message>
    <message>
        <source>its radio does not confirm its sends (radio fault)</source>
        <translation>無線モジュールが送信を確認しません（無線障害）</translation>
    </message>
    <message>
        <source>ABORT seq %1 written %2 times before letting go of the port (not waiting for its answer)</source>
        <translation>ポートを手放す前に ABORT seq %1 を %2 回書き込みました（応答は待ちません）</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: the transmitter got it damaged (try %3)</source>
        <translation>%1 seq %2 を再送：送信機に破損して届きました（試行 %3）</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: no answer (try %3)</source>
        <translation>%1 seq %2 を再送：応答なし（試行 %3）</translation>
    </message>
    <message>
        <source>the line to the transmitter damages data: %1 was sent %2 times; the transmitter got %3 of the copies damaged, %4 damaged answers came back, and %5 copies had no answer at all (check the cable and the baud rate)</source>
        <translation>送信機への回線がデータを破損しています：%1 を %2 回送信し、送信機には %3 回分が破損して届き、破損した応答が %4 件戻り、%5 回分には応答がありませんでした（ケーブルとボーレートを確認してください）</translation>
    </message>
    <message>
        <source>the transmitter&apos;s radio failed (a send was not confirmed) at slot %1: the run was stopped, %2 of %3 commands not sent; the cubes switch off by their watchdog</source>
        <translation>送信機の無線がスロット %1 で故障しました（送信が確認されませんでした）：実行を停止しました。%3 件中 %2 件のコマンドは未送信です。キューブはウォッチドッグでオフになります</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it was itself stalled for 1 s or more and could not hear the host; %2 of %3 commands not sent</source>
        <translation>送信機はスロット %1 で実行を停止しました：送信機自身が 1 秒以上停止していてホストを受信できませんでした。%3 件中 %2 件のコマンドは未送信です</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it stopped hearing the host; %2 of %3 commands not sent</source>
        <translation>送信機はスロット %1 で実行を停止しました：ホストからの通信が途絶えました。%3 件中 %2 件のコマンドは未送信です</translation>
    </message>
    <message>
        <source>the run was stopped at the transmitter (slot %1); %2 of %3 commands not sent</source>
        <translation>送信機側で実行が停止されました（スロット %1）。%3 件中 %2 件のコマンドは未送信です</translation>
    </message>
</context>
<context>
    <name>evmc::core</name>
    <message>
        <source>not valid JSON: %1</source>
        <translation>有効な JSON ではありません：%1</translation>
    </message>
    <message>
        <source>a project file holds a JSON object</source>
        <translation>プロジェクトファイルには JSON オブジェクトが必要です</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;evmc-project&quot;</source>
        <translation>&quot;format&quot; は &quot;evmc-project&quot; でなければなりません</translation>
    </message>
    <message>
        <source>unsupported project version (this evmc reads version %1)</source>
        <translation>未対応のプロジェクトバージョンです（この evmc はバージョン %1 を読めます）</translation>
    </message>
    <message>
        <source>unknown field &quot;%1&quot; (expected one of: %2)</source>
        <translation>不明なフィールド &quot;%1&quot;（次のいずれかが必要：%2）</translation>
    </message>
    <message>
        <source>missing the &quot;script&quot; object</source>
        <translation>&quot;script&quot; オブジェクトがありません</translation>
    </message>
    <message>
        <source>missing the &quot;configuration&quot; object</source>
        <translation>&quot;configuration&quot; オブジェクトがありません</translation>
    </message>
    <message>
        <source>next_step must be a whole number in 0..%1</source>
        <translation>next_step は 0..%1 の整数でなければなりません</translation>
    </message>
    <message>
        <source>cannot open the file</source>
        <translation>ファイルを開けません</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>キューブ %1 は存在しません</translation>
    </message>
    <message>
        <source>the named pivot cube %1 does not exist</source>
        <translation>指定されたピボットキューブ %1 は存在しません</translation>
    </message>
    <message>
        <source>cube %1 is not a face neighbour of cube %2 in the plane perpendicular to %3</source>
        <translation>キューブ %1 は %3 に垂直な平面内でキューブ %2 と面で隣接していません</translation>
    </message>
    <message>
        <source>cube %1 has no face neighbour in the plane perpendicular to %2 to pivot on</source>
        <translation>キューブ %1 には、%2 に垂直な平面内でピボットの支点となる面隣接キューブがありません</translation>
    </message>
    <message>
        <source>the path of cube %1 about cube %2 is obstructed by %3</source>
        <translation>キューブ %2 を中心とするキューブ %1 の経路が %3 によって妨げられています</translation>
    </message>
    <message>
        <source>moving cube %1 would split the structure: the other cubes would lose face contact</source>
        <translation>キューブ %1 を動かすと構造が分断されます：他のキューブが面の接触を失います</translation>
    </message>
    <message>
        <source>the start configuration has no cubes</source>
        <translation>開始構成にキューブがありません</translation>
    </message>
    <message>
        <source>the start has %1 cubes but the target %2 cells</source>
        <translation>開始構成のキューブは %1 個ですが、目標のセルは %2 個です</translation>
    </message>
    <message>
        <source>the start configuration is not face-connected</source>
        <translation>開始構成が面で連結していません</translation>
    </message>
    <message>
        <source>the target lists cell %1 twice</source>
        <translation>目標にセル %1 が 2 回記載されています</translation>
    </message>
    <message>
        <source>the target shape is not face-connected</source>
        <translation>目標形状が面で連結していません</translation>
    </message>
    <message>
        <source>cube type %1: the start has %2 more cubes than the target has cells</source>
        <translation>キューブの種類 %1：開始構成のキューブが目標のセルより %2 個多くあります</translation>
    </message>
    <message>
        <source>no legal way on was found with %1 of %2 cubes in place</source>
        <translation>%2 個中 %1 個のキューブが配置された状態で、次に進む合法な手が見つかりませんでした</translation>
    </message>
    <message>
        <source>the configuration has no cubes</source>
        <translation>構成にキューブがありません</translation>
    </message>
    <message>
        <source>cube ID %1 is out of range (1..%2)</source>
        <translation>キューブ ID %1 が範囲外です (1..%2)</translation>
    </message>
    <message>
        <source>cell %1 of cube %2 is out of range (coordinates within +-%3)</source>
        <translation>キューブ %2 のセル %1 が範囲外です（座標は +-%3 以内）</translation>
    </message>
    <message>
        <source>duplicate cube ID %1 (first used at line %2)</source>
        <translation>キューブ ID %1 が重複しています（最初の使用は %2 行目）</translation>
    </message>
    <message>
        <source>cube %1 is in cell %2, which cube %3 already occupies</source>
        <translation>キューブ %1 はセル %2 にありますが、そのセルはすでにキューブ %3 が占有しています</translation>
    </message>
    <message>
        <source>the shape is not face-connected: cubes %1 touch no face of the largest group (%2 cubes)</source>
        <translation>形状が面で連結していません：キューブ %1 は最大のグループ（キューブ %2 個）のどの面にも接していません</translation>
    </message>
    <message>
        <source>field &quot;%1&quot; is given twice</source>
        <translation>フィールド &quot;%1&quot; が 2 回指定されています</translation>
    </message>
    <message>
        <source>further errors not shown: %1</source>
        <translation>表示されていないその他のエラー: %1</translation>
    </message>
    <message>
        <source>expected a %1, found a %2</source>
        <translation>%1 が必要ですが、%2 が見つかりました</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>整数が必要ですが、%1 が見つかりました</translation>
    </message>
    <message>
        <source>%1 is out of range (%2..%3)</source>
        <translation>%1 が範囲外です (%2..%3)</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>数値が必要ですが、%1 が見つかりました</translation>
    </message>
    <message>
        <source>unknown format &quot;%1&quot; (expected &quot;evmc-script&quot; or &quot;evmc-shape&quot;)</source>
        <translation>不明な形式 &quot;%1&quot;（&quot;evmc-script&quot; または &quot;evmc-shape&quot; が必要）</translation>
    </message>
    <message>
        <source>missing field &quot;%1&quot;</source>
        <translation>フィールド &quot;%1&quot; がありません</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (%2)</source>
        <translation>形式バージョン %1 は、このプログラムが読めるバージョン (%2) より新しいものです</translation>
    </message>
    <message>
        <source>expected [x, y, z] with three whole numbers</source>
        <translation>3 つの整数からなる [x, y, z] が必要です</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a rotation of the cube (write the world directions of body X, Y and Z, e.g. &quot;+X+Y+Z&quot; or &quot;+Y-X+Z&quot;)</source>
        <translation>&quot;%1&quot; はキューブの回転ではありません（本体の X、Y、Z のワールド座標系での向きを書いてください。例：&quot;+X+Y+Z&quot; や &quot;+Y-X+Z&quot;）</translation>
    </message>
    <message>
        <source>a shape file holds no maneuvers (use &quot;format&quot;: &quot;evmc-script&quot;)</source>
        <translation>形状ファイルにはマニューバを含められません（&quot;format&quot;: &quot;evmc-script&quot; を使ってください）</translation>
    </message>
    <message>
        <source>there is no cube %1 in the configuration</source>
        <translation>構成にキューブ %1 がありません</translation>
    </message>
    <message>
        <source>axis &quot;%1&quot; is not X, Y or Z</source>
        <translation>軸 &quot;%1&quot; は X、Y、Z のいずれでもありません</translation>
    </message>
    <message>
        <source>direction &quot;%1&quot; is not CW or CCW</source>
        <translation>方向 &quot;%1&quot; は CW でも CCW でもありません</translation>
    </message>
    <message>
        <source>unknown CSV header &quot;%1&quot; (expected &quot;index,x,y,z,type&quot; or &quot;x,y,z[,r,g,b,alpha]&quot;)</source>
        <translation>不明な CSV ヘッダー &quot;%1&quot;（&quot;index,x,y,z,type&quot; または &quot;x,y,z[,r,g,b,alpha]&quot; が必要）</translation>
    </message>
    <message>
        <source>expected 5 fields (index,x,y,z,type), found %1</source>
        <translation>フィールドは 5 個 (index,x,y,z,type) 必要ですが、%1 個でした</translation>
    </message>
    <message>
        <source>expected 3, 6 or 7 fields (x,y,z[,r,g,b,alpha]), found %1</source>
        <translation>フィールドは 3、6、7 個 (x,y,z[,r,g,b,alpha]) のいずれかが必要ですが、%1 個でした</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number within +-%2</source>
        <translation>&quot;%1&quot; は +-%2 以内の整数ではありません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube index (0..%2)</source>
        <translation>&quot;%1&quot; はキューブのインデックス (0..%2) ではありません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube type (0..1000)</source>
        <translation>&quot;%1&quot; はキューブの種類 (0..1000) ではありません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; は数値ではありません</translation>
    </message>
    <message>
        <source>cube %1 did not reach its destination: it turned at most %2 of %3 degrees</source>
        <translation>キューブ %1 は移動先に到達しませんでした：%3 度のうち最大 %2 度しか回転しませんでした</translation>
    </message>
    <message>
        <source>cube %1 reached its destination but was not caught: it arrived at %2 deg/s and rebounded</source>
        <translation>キューブ %1 は移動先に到達しましたが捕捉されませんでした：%2 °/s で到達して跳ね返りました</translation>
    </message>
    <message>
        <source>the hinge between cubes %1 and %2 opened: the magnets could not hold it</source>
        <translation>キューブ %1 と %2 の間のヒンジが開きました：磁石で保持できませんでした</translation>
    </message>
    <message>
        <source>cube %1 collided with cube %2</source>
        <translation>キューブ %1 がキューブ %2 と衝突しました</translation>
    </message>
    <message>
        <source>no force model is available for the physics preview</source>
        <translation>物理プレビューに使える力モデルがありません</translation>
    </message>
    <message>
        <source>step %1 does not exist: the script has %2 step(s)</source>
        <translation>ステップ %1 は存在しません：スクリプトのステップ数は %2 です</translation>
    </message>
    <message>
        <source>step %1 cannot run: step %2 is illegal (%3)</source>
        <translation>ステップ %1 は実行できません：ステップ %2 が不正です (%3)</translation>
    </message>
    <message>
        <source>step %1: %2</source>
        <translation>ステップ %1：%2</translation>
    </message>
    <message>
        <source>step %1 is illegal: %2</source>
        <translation>ステップ %1 は不正です：%2</translation>
    </message>
    <message>
        <source>coil %1 must be positive (got %2 mm)</source>
        <translation>コイルの %1 は正の値でなければなりません（値：%2 mm）</translation>
    </message>
    <message>
        <source>coil turns must be a positive whole number (got %1)</source>
        <translation>コイルの巻数は正の整数でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>coil layers must be a positive whole number (got %1)</source>
        <translation>コイルの層数は正の整数でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>coil has more layers (%1) than turns (%2)</source>
        <translation>コイルの層数 (%1) が巻数 (%2) より多くなっています</translation>
    </message>
    <message>
        <source>wire gauge %1 AWG is outside 0..56</source>
        <translation>線径 %1 AWG が 0..56 の範囲外です</translation>
    </message>
    <message>
        <source>wire outer diameter %1 mm is smaller than its copper diameter %2 mm</source>
        <translation>線の外径 %1 mm が銅線径 %2 mm より小さくなっています</translation>
    </message>
    <message>
        <source>coil current is not a number</source>
        <translation>コイル電流が数値ではありません</translation>
    </message>
    <message>
        <source>core initial permeability must be at least 1 (got %1)</source>
        <translation>コアの初透磁率は 1 以上でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>core saturation flux density must be positive (got %1 T)</source>
        <translation>コアの飽和磁束密度は正の値でなければなりません（値：%1 T）</translation>
    </message>
    <message>
        <source>effective permeability must be positive (got %1)</source>
        <translation>実効透磁率は正の値でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>measured resistance and inductance cannot be negative</source>
        <translation>実測の抵抗とインダクタンスは負にできません</translation>
    </message>
    <message>
        <source>%1 turns per layer at a pitch of %2 mm need %3 mm, more than the winding length %4 mm</source>
        <translation>ピッチ %2 mm で 1 層あたり %1 回巻くには %3 mm 必要で、巻線長 %4 mm を超えています</translation>
    </message>
    <message>
        <source>the pitch %1 mm is finer than the wire (%2 mm): %3 layer(s) model a winding that needs about %4</source>
        <translation>ピッチ %1 mm が線径 (%2 mm) より細かくなっています：%3 層のモデルは、約 %4 が必要な巻線を表しています</translation>
    </message>
    <message>
        <source>a coil file holds one JSON object</source>
        <translation>コイルファイルには JSON オブジェクトを 1 つ記述します</translation>
    </message>
    <message>
        <source>unknown key (see docs/forces.md for the coil file keys)</source>
        <translation>不明なキー（コイルファイルのキーは docs/forces.md を参照）</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>整数が必要です</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>数値が必要です</translation>
    </message>
    <message>
        <source>%1 elements are too few for a coil of %2 layer(s)</source>
        <translation>%2 層のコイルには %1 要素では少なすぎます</translation>
    </message>
    <message>
        <source>the loop filament needs a whole number (3 or more) of elements per turn: %1 elements for %2 turns</source>
        <translation>ループフィラメントには 1 巻きあたり整数個（3 以上）の要素が必要です：%2 回巻きに対して %1 要素</translation>
    </message>
    <message>
        <source>unknown arrangement &apos;%1&apos;</source>
        <translation>不明な配置 &apos;%1&apos;</translation>
    </message>
    <message>
        <source>not an evmc force table (no &apos;# evmc force table 1&apos; line)</source>
        <translation>evmc の力テーブルではありません（&apos;# evmc force table 1&apos; の行がありません）</translation>
    </message>
    <message>
        <source>expected the column line gap_m,current_A,fx_N,fy_N,fz_N</source>
        <translation>列の行 gap_m,current_A,fx_N,fy_N,fz_N が必要です</translation>
    </message>
    <message>
        <source>expected five numbers</source>
        <translation>数値が 5 個必要です</translation>
    </message>
    <message>
        <source>the rows do not form a grid of at least 2 gaps, gap-major with ascending currents</source>
        <translation>行が、ギャップ 2 個以上で、ギャップ優先かつ電流昇順のグリッドを構成していません</translation>
    </message>
    <message>
        <source>coil 1: %1</source>
        <translation>コイル 1：%1</translation>
    </message>
    <message>
        <source>coil 2: %1</source>
        <translation>コイル 2：%1</translation>
    </message>
    <message>
        <source>the gap between the coils must be positive (got %1 mm)</source>
        <translation>コイル間のギャップは正の値でなければなりません（値：%1 mm）</translation>
    </message>
    <message>
        <source>coil %1&apos;s axis and reference must be perpendicular unit vectors</source>
        <translation>コイル %1 の軸と基準は互いに垂直な単位ベクトルでなければなりません</translation>
    </message>
    <message>
        <source>the coils overlap: their windings interpenetrate by %1 mm</source>
        <translation>コイルが重なっています：巻線が %1 mm 食い込んでいます</translation>
    </message>
    <message>
        <source>the header has no column &apos;%1&apos; (need current_A, gap_mm, force_N, trial)</source>
        <translation>ヘッダーに列 &apos;%1&apos; がありません（current_A, gap_mm, force_N, trial が必要）</translation>
    </message>
    <message>
        <source>%1 fields where the header has %2</source>
        <translation>ヘッダーは %2 フィールドですが、%1 フィールドあります</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; は数値ではありません</translation>
    </message>
    <message>
        <source>a current cannot be negative here (got %1 A)</source>
        <translation>ここでは電流を負にできません（値：%1 A）</translation>
    </message>
    <message>
        <source>the gap must be positive (got %1 mm)</source>
        <translation>ギャップは正の値でなければなりません（値：%1 mm）</translation>
    </message>
    <message>
        <source>the trial must be a whole number (got %1)</source>
        <translation>試行番号は整数でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>the uncertainty must be a positive number of newtons, at most %2 (got &apos;%1&apos;)</source>
        <translation>不確かさは %2 以下の正のニュートン値でなければなりません（入力: &apos;%1&apos;）</translation>
    </message>
    <message>
        <source>no header line (current_A, gap_mm, force_N, trial)</source>
        <translation>ヘッダー行がありません (current_A, gap_mm, force_N, trial)</translation>
    </message>
    <message>
        <source>no measurement rows</source>
        <translation>測定行がありません</translation>
    </message>
    <message>
        <source>the degree of mu(I) must be 0..6 (got %1)</source>
        <translation>mu(I) の次数は 0..6 でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>true または false が必要です</translation>
    </message>
    <message>
        <source>Launch</source>
        <translation>発射</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>移動</translation>
    </message>
    <message>
        <source>Catch</source>
        <translation>捕捉</translation>
    </message>
    <message>
        <source>caught</source>
        <translation>捕捉成功</translation>
    </message>
    <message>
        <source>did not reach</source>
        <translation>未到達</translation>
    </message>
    <message>
        <source>overshot</source>
        <translation>オーバーシュート</translation>
    </message>
    <message>
        <source>hinge opened</source>
        <translation>ヒンジが開いた</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>衝突</translation>
    </message>
    <message>
        <source>not simulated</source>
        <translation>未シミュレーション</translation>
    </message>
    <message>
        <source>the planner ran out of memory</source>
        <translation>プランナーのメモリが不足しました</translation>
    </message>
    <message>
        <source>placing the target anywhere compares every cube with every target cell: %1 cubes are more than the %2 it takes (place the target yourself)</source>
        <translation>目標を任意の位置に置くと、すべてのキューブをすべての目標セルと比較します: キューブ %1 個は上限 %2 個を超えています (目標の位置を自分で指定してください)</translation>
    </message>
    <message>
        <source>the start and the target span %1 x %2 x %3 cells, and the planner&apos;s grid over that box would have %4 cells, more than its limit of %5 (place the target nearer the start, or anywhere)</source>
        <translation>開始と目標は %1 x %2 x %3 セルにわたり、その直方体上のプランナーのグリッドは %4 セルとなり、上限 %5 を超えます (目標を開始の近くに置くか、任意の位置を指定してください)</translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation>JSON オブジェクトではありません: %1</translation>
    </message>
    <message>
        <source>expected a whole number of at least %1</source>
        <translation>%1 以上の整数が必要です</translation>
    </message>
    <message>
        <source>says %1 cubes, but initial.csv has %2</source>
        <translation>キューブ数は %1 とされていますが、initial.csv には %2 個あります</translation>
    </message>
    <message>
        <source>says %1 cube types, but initial.csv has %2</source>
        <translation>キューブの種類は %1 とされていますが、initial.csv には %2 種類あります</translation>
    </message>
    <message>
        <source>expected a number from 0 to below 1</source>
        <translation>0 以上 1 未満の数が必要です</translation>
    </message>
    <message>
        <source>cannot write the file: no space left on the device (the old file is unchanged)</source>
        <translation>ファイルを書き込めません: デバイスに空き容量がありません（元のファイルは変更されていません）</translation>
    </message>
    <message>
        <source>cannot write the file: the file system is read-only</source>
        <translation>ファイルを書き込めません: ファイルシステムが読み取り専用です</translation>
    </message>
    <message>
        <source>cannot write the file: permission denied</source>
        <translation>ファイルを書き込めません: アクセス権がありません</translation>
    </message>
    <message>
        <source>cannot write the file: its folder does not exist</source>
        <translation>ファイルを書き込めません: フォルダーが存在しません</translation>
    </message>
    <message>
        <source>cannot write the file: it is a folder</source>
        <translation>ファイルを書き込めません: フォルダーです</translation>
    </message>
    <message>
        <source>cannot write the file: too large for the file system (the old file is unchanged)</source>
        <translation>ファイルを書き込めません: ファイルシステムには大きすぎます（元のファイルは変更されていません）</translation>
    </message>
    <message>
        <source>cannot write the file: %1 (the old file is unchanged)</source>
        <translation>ファイルを書き込めません: %1（元のファイルは変更されていません）</translation>
    </message>
    <message>
        <source>a gap, current or force is out of range (gap above 0 up to %1 m, |current| up to %2 A, |force| up to %3 N)</source>
        <translation>ギャップ、電流または力が範囲外です（ギャップは 0 より大きく %1 m 以下、|電流| は %2 A 以下、|力| は %3 N 以下）</translation>
    </message>
    <message>
        <source>the axis_offset_m or direction line is out of range (an offset under 1 m, a unit direction)</source>
        <translation>axis_offset_m または direction の行が範囲外です（オフセットは 1 m 未満、方向は単位ベクトル）</translation>
    </message>
    <message>
        <source>the current %1 A is out of range (0 to %2 A)</source>
        <translation>電流 %1 A は範囲外です（0〜%2 A）</translation>
    </message>
    <message>
        <source>the gap %1 mm is out of range (above 0, up to %2 mm)</source>
        <translation>ギャップ %1 mm は範囲外です（0 より大きく %2 mm 以下）</translation>
    </message>
    <message>
        <source>the force %1 N is out of range (at most %2 N either way)</source>
        <translation>力 %1 N は範囲外です（どちら向きも最大 %2 N）</translation>
    </message>
    <message>
        <source>launch</source>
        <translation>発射</translation>
    </message>
    <message>
        <source>hinge</source>
        <translation>ヒンジ</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <source>catch</source>
        <translation>捕捉</translation>
    </message>
    <message>
        <source>the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB</source>
        <translation>ファイルは %1 MiB です。evmc が読み込めるスクリプト、形状、プロジェクトのファイルは %2 MiB までです</translation>
    </message>
    <message>
        <source>the air table turns cubes about Z only; cube %1 turns about %2</source>
        <translation>エアテーブルはキューブを Z 軸周りにしか回転させません。キューブ %1 は %2 軸周りに回転します</translation>
    </message>
    <message>
        <source>the air table holds one layer of cubes; cube %1 is at z = %2, cube %3 at z = %4</source>
        <translation>エアテーブルに載るのはキューブ 1 層だけです。キューブ %1 は z = %2、キューブ %3 は z = %4 にあります</translation>
    </message>
    <message>
        <source>the 2-link pendulum model takes two cubes; this lattice has %1</source>
        <translation>2 リンク振り子モデルはキューブ 2 個を扱います。この格子には %1 個あります</translation>
    </message>
    <message>
        <source>the point-mass pendulum is singular at %1 s (its links come into line); use rigid cubes</source>
        <translation>質点振り子は %1 s で特異になります（リンクが一直線に並ぶため）。剛体キューブを使ってください</translation>
    </message>
    <message>
        <source>a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3</source>
        <translation>%1 次の mu(I) には異なる非ゼロ電流が少なくとも %2 個必要です。データには %3 個あります</translation>
    </message>
    <message>
        <source>air-table pivot</source>
        <translation>エアテーブルのピボット</translation>
    </message>
    <message>
        <source>air-table traversal</source>
        <translation>エアテーブルのトラバース</translation>
    </message>
    <message>
        <source>microgravity pivot</source>
        <translation>微小重力のピボット</translation>
    </message>
    <message>
        <source>microgravity</source>
        <translation>微小重力</translation>
    </message>
    <message>
        <source>airtable</source>
        <translation>エアテーブル</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>重力</translation>
    </message>
    <message>
        <source>pivot</source>
        <translation>ピボット</translation>
    </message>
    <message>
        <source>traversal</source>
        <translation>トラバース</translation>
    </message>
</context>
</TS>
