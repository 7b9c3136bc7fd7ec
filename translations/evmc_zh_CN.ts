<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>evmc::app::BuiltIn</name>
    <message>
        <source>Four-cube demo</source>
        <translation>四立方体演示</translation>
    </message>
    <message>
        <source>Four cubes in a row: cube 4 pivots onto cube 3, traverses over cubes 2 and 1, pivots down at the far end; then cube 3 pivots out of the plane about Y.</source>
        <translation>四个立方体排成一行：立方体 4 枢转到立方体 3 上，横移立方体 2 和 1，在远端向下枢转；然后立方体 3 绕 Y 轴枢转出平面。</translation>
    </message>
    <message>
        <source>Pivot primitive</source>
        <translation>枢转基本机动</translation>
    </message>
    <message>
        <source>The paper&apos;s pivot: cube 2 swings 180 degrees about its shared edge with cube 1 and lands on top of it.</source>
        <translation>论文中的枢转：立方体 2 绕其与立方体 1 的公共棱旋转 180 度，落在其上方。</translation>
    </message>
    <message>
        <source>Traversal primitive</source>
        <translation>横移基本机动</translation>
    </message>
    <message>
        <source>The paper&apos;s traversal: cube 3 turns 90 degrees from the face of cube 1 onto the face of cube 2.</source>
        <translation>论文中的横移：立方体 3 从立方体 1 的面转 90 度到立方体 2 的面上。</translation>
    </message>
    <message>
        <source>chair to table</source>
        <translation>椅子到桌子</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 9 maneuvers, reached.</source>
        <translation>由 evmc plan 规划：9 个机动，已到达。</translation>
    </message>
    <message>
        <source>table to couch</source>
        <translation>桌子到沙发</translation>
    </message>
    <message>
        <source>Planned by evmc plan: 31 maneuvers, reached.</source>
        <translation>由 evmc plan 规划：31 个机动，已到达。</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>椅子</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube chair: 3x3 seat at y=1, back at y=2..3 along z=0, four legs at y=0 (y is up).</source>
        <translation>论文中的 19 立方体椅子：3x3 座面在 y=1，靠背沿 z=0 在 y=2..3，四条腿在 y=0（y 向上）。</translation>
    </message>
    <message>
        <source>Couch</source>
        <translation>沙发</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube couch: 5x2 seat at y=1, back at y=2 along z=0, four legs at y=0 (y is up).</source>
        <translation>论文中的 19 立方体沙发：5x2 座面在 y=1，靠背沿 z=0 在 y=2，四条腿在 y=0（y 向上）。</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>桌子</translation>
    </message>
    <message>
        <source>The paper&apos;s 19-cube table: 3x3 top at y=1, two rails at y=0 (z=0 and z=2), four legs at y=-1 (y is up).</source>
        <translation>论文中的 19 立方体桌子：3x3 桌面在 y=1，两根横档在 y=0（z=0 和 z=2），四条腿在 y=-1（y 向上）。</translation>
    </message>
</context>
<context>
    <name>evmc::app::Document</name>
    <message>
        <source>cell %1 is already occupied</source>
        <translation>单元 %1 已被占用</translation>
    </message>
    <message>
        <source>cell %1 touches no cube face</source>
        <translation>单元 %1 未与任何立方体的面相接</translation>
    </message>
    <message>
        <source>cell %1 cannot take a cube</source>
        <translation>单元 %1 无法放置立方体</translation>
    </message>
    <message>
        <source>Add cube %1</source>
        <translation>添加立方体 %1</translation>
    </message>
    <message>
        <source>nothing is selected</source>
        <translation>未选择任何对象</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>不存在立方体 %1</translation>
    </message>
    <message>
        <source>removing these cubes would split the structure</source>
        <translation>移除这些立方体会使结构断开</translation>
    </message>
    <message>
        <source>Remove cube %1</source>
        <translation>移除立方体 %1</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cube(s)</source>
        <translation>
            <numerusform>移除 %n 个立方体</numerusform>
        </translation>
    </message>
    <message>
        <source>cell %1 is occupied</source>
        <translation>单元 %1 已被占用</translation>
    </message>
    <message>
        <source>the moved cubes would not be face-connected to the rest</source>
        <translation>移动后的立方体将不再与其余部分面相连</translation>
    </message>
    <message numerus="yes">
        <source>Move %n cube(s)</source>
        <translation>
            <numerusform>移动 %n 个立方体</numerusform>
        </translation>
    </message>
    <message>
        <source>pivot of cube %1</source>
        <translation>立方体 %1 的枢转</translation>
    </message>
    <message>
        <source>traversal of cube %1</source>
        <translation>立方体 %1 的横移</translation>
    </message>
    <message>
        <source>maneuver of cube %1</source>
        <translation>立方体 %1 的机动</translation>
    </message>
    <message>
        <source>The saved configuration is not the one the script leads to at step %1; the script&apos;s is shown.</source>
        <translation>保存的构型不是脚本在第 %1 步得到的构型；显示脚本的构型。</translation>
    </message>
    <message>
        <source>Append %1</source>
        <translation>追加%1</translation>
    </message>
    <message>
        <source>Insert %1 as step %2</source>
        <translation>将%1插入为第 %2 步</translation>
    </message>
    <message>
        <source>there is no step %1</source>
        <translation>没有第 %1 步</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>未选择步骤</translation>
    </message>
    <message>
        <source>Delete step %1</source>
        <translation>删除第 %1 步</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n steps</source>
        <translation>
            <numerusform>删除 %n 个步骤</numerusform>
        </translation>
    </message>
    <message>
        <source>Duplicate step %1</source>
        <translation>复制第 %1 步</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n steps</source>
        <translation>
            <numerusform>复制 %n 个步骤</numerusform>
        </translation>
    </message>
    <message>
        <source>steps move one place at a time</source>
        <translation>步骤每次移动一个位置</translation>
    </message>
    <message>
        <source>step %1 is already the first</source>
        <translation>第 %1 步已是第一步</translation>
    </message>
    <message>
        <source>step %1 is already the last</source>
        <translation>第 %1 步已是最后一步</translation>
    </message>
    <message>
        <source>Move step %1 up</source>
        <translation>上移第 %1 步</translation>
    </message>
    <message>
        <source>Move step %1 down</source>
        <translation>下移第 %1 步</translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps up</source>
        <translation>
            <numerusform>上移 %n 个步骤</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move %n steps down</source>
        <translation>
            <numerusform>下移 %n 个步骤</numerusform>
        </translation>
    </message>
    <message>
        <source>step %1 is already there</source>
        <translation>第 %1 步已在该位置</translation>
    </message>
    <message>
        <source>Move step %1 to %2</source>
        <translation>将第 %1 步移到第 %2 步</translation>
    </message>
    <message>
        <source>the new order does not hold every step once</source>
        <translation>新顺序没有恰好包含每个步骤一次</translation>
    </message>
    <message>
        <source>nothing changed</source>
        <translation>没有变化</translation>
    </message>
    <message numerus="yes">
        <source>Reorder %n steps</source>
        <translation>
            <numerusform>重新排序 %n 个步骤</numerusform>
        </translation>
    </message>
    <message>
        <source>a wait lasts 0 to 3600 s</source>
        <translation>等待时间为 0 到 3600 s</translation>
    </message>
    <message>
        <source>a phase lasts 0 to 60 s</source>
        <translation>阶段时长为 0 到 60 s</translation>
    </message>
    <message>
        <source>the PWM duty is 0 to 255</source>
        <translation>PWM 占空比为 0 到 255</translation>
    </message>
    <message>
        <source>Edit step %1</source>
        <translation>编辑第 %1 步</translation>
    </message>
    <message>
        <source>a wait goes before a step: select one</source>
        <translation>等待位于某一步之前：请选择一步</translation>
    </message>
    <message>
        <source>a wait must last longer than 0 s</source>
        <translation>等待时间必须大于 0 s</translation>
    </message>
    <message>
        <source>Wait %1 s before step %2</source>
        <translation>在第 %2 步前等待 %1 s</translation>
    </message>
    <message>
        <source>the start configuration is edited before step 1 only (the view shows the configuration before step %1): go to the start, or make this configuration the new start (Script menu)</source>
        <translation>起始构型只能在第 1 步之前编辑（视图显示第 %1 步之前的构型）：请回到起点，或将此构型设为新的起点（脚本菜单）</translation>
    </message>
    <message>
        <source>the last cube stays</source>
        <translation>最后一个立方体必须保留</translation>
    </message>
    <message>
        <source>the configuration shown is already the start</source>
        <translation>显示的构型已是起点</translation>
    </message>
    <message>
        <source>Make the configuration before step %1 the start</source>
        <translation>将第 %1 步之前的构型设为起点</translation>
    </message>
</context>
<context>
    <name>evmc::app::ForcesDock</name>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>实测均值 ± 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>实测（原始数据）</translation>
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
        <translation>多项式 mu(I) = c0 + c1 I + ... 的次数</translation>
    </message>
    <message>
        <source>Load measured CSV...</source>
        <translation>加载实测 CSV...</translation>
    </message>
    <message>
        <source>Calibrate mu(I)</source>
        <translation>标定 mu(I)</translation>
    </message>
    <message>
        <source>Least-squares fit of mu(I) to the loaded measurements</source>
        <translation>用最小二乘法将 mu(I) 拟合到已加载的测量值</translation>
    </message>
    <message>
        <source>Export plot...</source>
        <translation>导出曲线图...</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>导出 CSV...</translation>
    </message>
    <message>
        <source>gap between windings (mm)</source>
        <translation>绕组间的间隙 (mm)</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>电流 (A)</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>力 (mN)</translation>
    </message>
    <message>
        <source>Current (force vs gap)</source>
        <translation>电流（力随间隙变化）</translation>
    </message>
    <message>
        <source>Gap (force vs current)</source>
        <translation>间隙（力随电流变化）</translation>
    </message>
    <message>
        <source>mu(I) degree</source>
        <translation>mu(I) 的次数</translation>
    </message>
    <message>
        <source>%1: no measurements</source>
        <translation>%1：没有测量值</translation>
    </message>
    <message>
        <source>%1, line %2: gap %3 mm cannot be computed</source>
        <translation>%1，第 %2 行：无法计算间隙 %3 mm</translation>
    </message>
    <message>
        <source>Load measurements first</source>
        <translation>请先加载测量值</translation>
    </message>
    <message>
        <source>predicted, fitted mu(I)</source>
        <translation>预测，拟合的 mu(I)</translation>
    </message>
    <message>
        <source>predicted, mu = %1</source>
        <translation>预测，mu = %1</translation>
    </message>
    <message>
        <source>%1: the file must end in .png or .pdf</source>
        <translation>%1：文件必须以 .png 或 .pdf 结尾</translation>
    </message>
    <message>
        <source>Load measured forces</source>
        <translation>加载实测力</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV 文件 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>已加载 %1</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>导出曲线图</translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf)</source>
        <translation>PNG (*.png);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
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
            <numerusform>%1：%n 行。拟合的 mu(%2 A) = %3；残差均方根 %4 mN；R^2 = %5</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::LinkDock</name>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>A listed serial port, or any path such as /dev/pts/5</source>
        <translation>列出的串口，或任意路径，例如 /dev/pts/5</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>波特率：</translation>
    </message>
    <message>
        <source>Raise DTR (resets a Nano on open)</source>
        <translation>拉高 DTR（打开时复位 Nano）</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>状态：</translation>
    </message>
    <message>
        <source>Health:</source>
        <translation>健康状况：</translation>
    </message>
    <message>
        <source>Schedule</source>
        <translation>时间表</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Message slot:</source>
        <translation>消息时隙：</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>整个脚本</translation>
    </message>
    <message>
        <source>Send:</source>
        <translation>发送：</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>待发</translation>
    </message>
    <message>
        <source>Upload and arm; the transmitter&apos;s button starts it</source>
        <translation>上传并进入待发状态；由发射器的按钮启动</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>触发</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Every magnet off at once, ahead of the queue, then stop</source>
        <translation>越过队列立即关闭所有磁铁，然后停止</translation>
    </message>
    <message>
        <source>Power down all</source>
        <translation>全部断电</translation>
    </message>
    <message>
        <source>Progress:</source>
        <translation>进度：</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Save log...</source>
        <translation>保存日志...</translation>
    </message>
    <message>
        <source>Save the link log</source>
        <translation>保存链路日志</translation>
    </message>
    <message>
        <source>Logs (*.log *.txt)</source>
        <translation>日志 (*.log *.txt)</translation>
    </message>
    <message>
        <source>Type or pick a port first.</source>
        <translation>请先输入或选择端口。</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>waiting for the transmitter...</source>
        <translation>正在等待发射器...</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>正在传输</translation>
    </message>
    <message>
        <source>failed (connect again)</source>
        <translation>失败（请重新连接）</translation>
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
        <translation>当前步骤</translation>
    </message>
    <message>
        <source>Selected steps</source>
        <translation>所选步骤</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <source>The script has no steps: record some in the viewport.</source>
        <translation>脚本没有步骤：请在视图中录制。</translation>
    </message>
    <message>
        <source>No step is selected.</source>
        <translation>未选择步骤。</translation>
    </message>
    <message>
        <source>Every step has run: go back to send one.</source>
        <translation>所有步骤均已运行：请返回以发送。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: nothing can be sent from there.</source>
        <translation>第 %1 步不合法：从该处起无法发送。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: the run stops before it.</source>
        <translation>第 %1 步不合法：运行在其之前停止。</translation>
    </message>
    <message>
        <source>Step %1: cube %2 is beyond the 16-bit command word (IDs 1 to %3)</source>
        <translation>第 %1 步：立方体 %2 超出 16 位命令字范围（ID 1 到 %3）</translation>
    </message>
    <message>
        <source>release</source>
        <translation>释放</translation>
    </message>
    <message>
        <source>Step %1: cube %2 magnet %3 is switched on at PWM duty 0: the cube leaves it off</source>
        <translation>第 %1 步：立方体 %2 的磁铁 %3 以 PWM 占空比 0 开启：立方体会保持关闭</translation>
    </message>
    <message>
        <source>Step %1: PWM duty %2 is outside the transmitter&apos;s 0 to 255; it is sent as %3</source>
        <translation>第 %1 步：PWM 占空比 %2 超出发射器的 0 到 255；按 %3 发送</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>等待中</translation>
    </message>
    <message>
        <source>step %1 of %2, %3</source>
        <translation>第 %1 步，共 %2 步，%3</translation>
    </message>
    <message>
        <source>steps %1 to %2 done</source>
        <translation>第 %1 到 %2 步已完成</translation>
    </message>
    <message>
        <source>stopped at %1</source>
        <translation>停止于%1</translation>
    </message>
    <message>
        <source>Cannot save the log: %1</source>
        <translation>无法保存日志：%1</translation>
    </message>
    <message>
        <source>Raise DTR</source>
        <translation>拉高 DTR</translation>
    </message>
    <message numerus="yes">
        <source>Step %1, %2: slot %3 has %4 commands; one radio message carries %5, so %n spill(s) into the next slot (%6 ms late)</source>
        <translation>
            <numerusform>步骤 %1，%2：时隙 %3 有 %4 条命令；一条无线消息携带 %5 条，因此 %n 条顺延到下一个时隙（晚 %6 ms）</numerusform>
        </translation>
    </message>
    <message>
        <source>round trip %1; acknowledged %2, refused %3, sent again %4, errors %5</source>
        <translation>往返 %1；已确认 %2，被拒 %3，重发 %4，错误 %5</translation>
    </message>
    <message numerus="yes">
        <source>Steps %1 to %2: %Ln command(s) in %3 slots of %4 ms (%5 s)</source>
        <translation>
            <numerusform>第 %1 到 %2 步：%Ln 条命令，%3 个 %4 ms 时隙（%5 s）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::MainWindow</name>
    <message>
        <source>EVMC projects (*.evmc);;Scripts and shapes (*.json *.csv);;All files (*)</source>
        <translation>EVMC 项目 (*.evmc);;脚本和形状 (*.json *.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Maneuvers</source>
        <translation>机动</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>链路</translation>
    </message>
    <message>
        <source>The new language applies from the next start.</source>
        <translation>新语言将在下次启动时生效。</translation>
    </message>
    <message>
        <source>Ready. Open a project or pick a built-in script in the Maneuvers dock.</source>
        <translation>就绪。打开一个项目，或在“机动”面板中选择内置脚本。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>新建(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>打开(&amp;O)...</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As...</source>
        <translation>另存为(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Maneuver Mode (select, then click an arrow)</source>
        <translation>机动模式(&amp;M)（先选择，再点击箭头）</translation>
    </message>
    <message>
        <source>&amp;Add Cubes (click a face)</source>
        <translation>添加立方体(&amp;A)（点击一个面）</translation>
    </message>
    <message>
        <source>Remo&amp;ve Cubes (click a cube)</source>
        <translation>移除立方体(&amp;V)（点击一个立方体）</translation>
    </message>
    <message>
        <source>&amp;Delete Selection</source>
        <translation>删除所选(&amp;D)</translation>
    </message>
    <message>
        <source>Select &amp;None</source>
        <translation>取消选择(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Fit to View</source>
        <translation>适应视图(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>面板(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About EVMC</source>
        <translation>关于 EVMC(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 &amp;Qt</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1[*] - EVMC</source>
        <translation>%1[*] - EVMC</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them first?</source>
        <translation>项目有未保存的更改。是否先保存？</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <source>Save As</source>
        <translation>另存为</translation>
    </message>
    <message>
        <source>EVMC projects (*.evmc)</source>
        <translation>EVMC 项目 (*.evmc)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>About EVMC</source>
        <translation>关于 EVMC</translation>
    </message>
    <message>
        <source>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel Mission Control: design lattices of ElectroVoxel cubes, script their pivots and traversals, see every electromagnet each phase switches, and stream the commands to the cubes.&lt;/p&gt;&lt;p&gt;After Nisser et al., &lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt; (ICRA 2022).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;EVMC %1&lt;/h3&gt;&lt;p&gt;ElectroVoxel 任务控制：设计 ElectroVoxel 立方体阵列，编写其翻转与平移脚本，查看每个阶段切换的每一个电磁铁，并将指令发送给立方体。&lt;/p&gt;&lt;p&gt;参考 Nisser 等，&lt;i&gt;ElectroVoxel: Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots&lt;/i&gt;（ICRA 2022）。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Preview</source>
        <translation>预览</translation>
    </message>
    <message>
        <source>Forces</source>
        <translation>力</translation>
    </message>
    <message>
        <source>&amp;Plan to Target...</source>
        <translation>规划到目标(&amp;P)...</translation>
    </message>
    <message numerus="yes">
        <source>Planned %n maneuver(s)</source>
        <translation>
            <numerusform>已规划 %n 个机动</numerusform>
        </translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>Restart EVMC now in the new language?</source>
        <translation>现在以新语言重新启动 EVMC 吗？</translation>
    </message>
    <message>
        <source>The run is complete.</source>
        <translation>运行完成。</translation>
    </message>
    <message>
        <source>The run stopped at step %1; every magnet is off.</source>
        <translation>运行在第 %1 步停止；所有磁铁已关闭。</translation>
    </message>
    <message>
        <source>Edit the start</source>
        <translation>编辑起点</translation>
    </message>
    <message>
        <source>Cubes are added, removed and moved in the start configuration, before step 1; the view shows the configuration before step %1.

Make this configuration the new start? The steps before it leave the script (Undo brings them back).</source>
        <translation>立方体的添加、删除和移动在起始构型（第 1 步之前）中进行；视图显示第 %1 步之前的构型。

将此构型设为新的起点吗？其之前的步骤将离开脚本（撤销可恢复）。</translation>
    </message>
    <message numerus="yes">
        <source>Plan of %n maneuver(s)</source>
        <translation>
            <numerusform>%n 个机动的规划</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Script</source>
        <translation>脚本(&amp;S)</translation>
    </message>
    <message>
        <source>Make This Configuration the &amp;Start</source>
        <translation>将此构型设为起点(&amp;S)</translation>
    </message>
    <message>
        <source>The configuration shown is the new start.</source>
        <translation>显示的构型已成为新的起点。</translation>
    </message>
    <message>
        <source>&amp;Export Script...</source>
        <translation>导出脚本(&amp;E)...</translation>
    </message>
    <message>
        <source>Export Script</source>
        <translation>导出脚本</translation>
    </message>
    <message>
        <source>Scripts (*.json)</source>
        <translation>脚本 (*.json)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>(step %1 is illegal: run-script stops there)</source>
        <translation>（第 %1 步不合法：run-script 会在此停止）</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %Ln cube(s)</source>
        <translation>
            <numerusform>已打开 %1：%Ln 个立方体</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::ManeuverDock</name>
    <message>
        <source>Release</source>
        <translation>释放</translation>
    </message>
    <message>
        <source>Built-in scripts and shapes</source>
        <translation>内置脚本和形状</translation>
    </message>
    <message>
        <source>Open script...</source>
        <translation>打开脚本...</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>单步</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Stop after the current maneuver</source>
        <translation>在当前机动结束后停止</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>立即停止</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>即时</translation>
    </message>
    <message>
        <source>Animation speed: 1 x is real time, 0 skips the animation</source>
        <translation>动画速度：1 x 为实时，0 跳过动画</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <source>Phase / cube</source>
        <translation>阶段 / 立方体</translation>
    </message>
    <message>
        <source>Magnet</source>
        <translation>磁铁</translation>
    </message>
    <message>
        <source>Polarity</source>
        <translation>极性</translation>
    </message>
    <message>
        <source>Duty</source>
        <translation>占空比</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>作用</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>以立方体 %1 为支点</translation>
    </message>
    <message>
        <source>Step %1: %2 of cube %3 on cube %4, %5 s</source>
        <translation>第 %1 步：立方体 %3 以立方体 %4 为支点的%2，%5 秒</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>立方体 %1</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1（%2 秒）</translation>
    </message>
    <message>
        <source>The script has run to its end.</source>
        <translation>脚本已执行到末尾。</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>script&apos;s</source>
        <translation>脚本值</translation>
    </message>
    <message>
        <source>Run the current step</source>
        <translation>运行当前步骤</translation>
    </message>
    <message>
        <source>Run the steps one after another</source>
        <translation>依次运行各步骤</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>起点</translation>
    </message>
    <message>
        <source>Back to the start configuration (step 1)</source>
        <translation>回到起始构型（第 1 步）</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>录制(&amp;R)</translation>
    </message>
    <message>
        <source>On: a click on a green arrow adds the maneuver after the current step. Off: it only previews it</source>
        <translation>开：点击绿色箭头会在当前步骤后添加机动。关：仅预览</translation>
    </message>
    <message>
        <source>&amp;Delete Steps</source>
        <translation>删除步骤(&amp;D)</translation>
    </message>
    <message>
        <source>Delete the selected steps</source>
        <translation>删除所选步骤</translation>
    </message>
    <message>
        <source>D&amp;uplicate Steps</source>
        <translation>复制步骤(&amp;U)</translation>
    </message>
    <message>
        <source>Copy the selected steps after the last of them</source>
        <translation>将所选步骤复制到其中最后一步之后</translation>
    </message>
    <message>
        <source>Move Steps &amp;Up</source>
        <translation>上移步骤(&amp;U)</translation>
    </message>
    <message>
        <source>Move the selected steps one place earlier</source>
        <translation>将所选步骤前移一位</translation>
    </message>
    <message>
        <source>Move Steps Do&amp;wn</source>
        <translation>下移步骤(&amp;W)</translation>
    </message>
    <message>
        <source>Move the selected steps one place later</source>
        <translation>将所选步骤后移一位</translation>
    </message>
    <message>
        <source>Insert &amp;Wait</source>
        <translation>插入等待(&amp;W)</translation>
    </message>
    <message>
        <source>Wait 0.5 s more before the selected step</source>
        <translation>在所选步骤前多等待 0.5 s</translation>
    </message>
    <message>
        <source>&amp;Go to Step</source>
        <translation>转到步骤(&amp;G)</translation>
    </message>
    <message>
        <source>Show the configuration before the selected step</source>
        <translation>显示所选步骤之前的构型</translation>
    </message>
    <message>
        <source>no step is selected</source>
        <translation>未选择步骤</translation>
    </message>
    <message>
        <source>Steps:</source>
        <translation>步骤：</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>录制</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>上移</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>下移</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>等待</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>转到</translation>
    </message>
    <message>
        <source>Selected step</source>
        <translation>所选步骤</translation>
    </message>
    <message>
        <source>Wait before:</source>
        <translation>之前等待：</translation>
    </message>
    <message>
        <source>Launch:</source>
        <translation>发射：</translation>
    </message>
    <message>
        <source>Travel:</source>
        <translation>行进：</translation>
    </message>
    <message>
        <source>Catch:</source>
        <translation>捕获：</translation>
    </message>
    <message>
        <source>PWM duty of every magnet of this maneuver, 0..255</source>
        <translation>此机动所有磁铁的 PWM 占空比，0..255</translation>
    </message>
    <message>
        <source>PWM duty:</source>
        <translation>PWM 占空比：</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <source>%1. %2 about %3 %4</source>
        <translation>%1. %2 绕 %3 %4</translation>
    </message>
    <message>
        <source>(wait %1 s)</source>
        <translation>（等待 %1 s）</translation>
    </message>
    <message>
        <source>[own timing]</source>
        <translation>［自定时序］</translation>
    </message>
    <message>
        <source>%1  -- step %2 illegal: %3</source>
        <translation>%1  -- 第 %2 步不合法：%3</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>第 %1 步</translation>
    </message>
    <message>
        <source>The script has no maneuvers: with Record on, click a green arrow.</source>
        <translation>脚本没有机动：打开录制后点击绿色箭头。</translation>
    </message>
    <message>
        <source>Every step has run.</source>
        <translation>所有步骤均已运行。</translation>
    </message>
    <message>
        <source>Step %1 is illegal: %2</source>
        <translation>第 %1 步不合法：%2</translation>
    </message>
    <message>
        <source>Stopped before step %1, which is illegal: %2</source>
        <translation>在不合法的第 %1 步之前停止：%2</translation>
    </message>
    <message>
        <source>Ste&amp;p</source>
        <translation>单步(&amp;P)</translation>
    </message>
    <message>
        <source>P&amp;lay</source>
        <translation>播放(&amp;L)</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <source>Back to the S&amp;tart</source>
        <translation>回到起点(&amp;T)</translation>
    </message>
</context>
<context>
    <name>evmc::app::PlanDialog</name>
    <message>
        <source>Plan to target</source>
        <translation>规划到目标</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>内置：%1</translation>
    </message>
    <message>
        <source>File...</source>
        <translation>文件...</translation>
    </message>
    <message>
        <source>Target shape:</source>
        <translation>目标形状：</translation>
    </message>
    <message>
        <source>Place the target anywhere (best translation)</source>
        <translation>将目标放置于任意位置（最佳平移量）</translation>
    </message>
    <message>
        <source>Cube types must match</source>
        <translation>立方体类型必须匹配</translation>
    </message>
    <message>
        <source>no cap</source>
        <translation>无上限</translation>
    </message>
    <message>
        <source> maneuvers</source>
        <translation> 个机动</translation>
    </message>
    <message>
        <source>Move cap:</source>
        <translation>步数上限：</translation>
    </message>
    <message numerus="yes">
        <source>Start: %n cube(s).</source>
        <translation>
            <numerusform>起始：%n 个立方体。</numerusform>
        </translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>规划</translation>
    </message>
    <message>
        <source>Load as script</source>
        <translation>作为脚本加载</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>正在取消...</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>目标形状</translation>
    </message>
    <message>
        <source>Shapes and scripts (*.json *.csv);;All files (*)</source>
        <translation>形状和脚本 (*.json *.csv);;所有文件 (*)</translation>
    </message>
    <message numerus="yes">
        <source>Target: %1, %n cube(s).</source>
        <translation>
            <numerusform>目标：%1，%n 个立方体。</numerusform>
        </translation>
    </message>
    <message>
        <source>Planning...</source>
        <translation>正在规划...</translation>
    </message>
    <message>
        <source>Plan to %1</source>
        <translation>到 %1 的规划</translation>
    </message>
    <message>
        <source>Planned by EVMC: %1 maneuvers (%2 pivots, %3 traversals), %4 of %5 cubes on the target.</source>
        <translation>由 EVMC 规划：%1 个机动（%2 次翻转，%3 次平移），%5 个立方体中有 %4 个位于目标上。</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Processor time for the whole planning: building a complete plan, then shortening it</source>
        <translation>整个规划的处理器时间：先构建完整方案，再缩短它</translation>
    </message>
    <message>
        <source>Time budget:</source>
        <translation>时间预算：</translation>
    </message>
    <message numerus="yes">
        <source>The target has %n cube(s), the configuration %1: they must be equal.</source>
        <translation>
            <numerusform>目标有 %n 个立方体，当前构型有 %1 个：二者必须相等。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 2 of 2, shortening: the best complete plan has %n maneuver(s); %1 of %2 s of processor time used (Cancel keeps the best plan).</source>
        <translation>
            <numerusform>第 2 阶段（共 2 阶段），缩短中：最佳完整方案有 %n 个机动；已用处理器时间 %1 秒（共 %2 秒）（取消将保留最佳方案）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n cube(s) on the target</source>
        <translation>
            <numerusform>%1 个立方体（共 %n 个）在目标上</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The move cap stopped the plan after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>动作上限在 %n 个机动后终止了规划：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>No legal way on after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>%n 个机动后没有合法的后续：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Cancelled after %n maneuver(s): %1.</source>
        <translation>
            <numerusform>%n 个机动后已取消：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stage 1 of 2, building a complete plan: %1 of %n cube(s) placed; maneuvers so far: %2.</source>
        <translation>
            <numerusform>第 1 阶段（共 2 阶段），构建完整方案：已放置 %1 个立方体（共 %n 个）；目前机动数：%2。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reached the target in %n maneuver(s) (pivots: %1, traversals: %2); %3 s of processor time, %4 s in all.</source>
        <translation>
            <numerusform>用 %n 次机动到达目标（枢转：%1，横移：%2）；处理器时间 %3 秒，总计 %4 秒。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>evmc::app::PreviewDock</name>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>Microgravity</source>
        <translation>微重力</translation>
    </message>
    <message>
        <source>Air table</source>
        <translation>气浮台</translation>
    </message>
    <message>
        <source>Gravity on a table</source>
        <translation>桌面重力</translation>
    </message>
    <message>
        <source>Current maneuver</source>
        <translation>当前机动</translation>
    </message>
    <message>
        <source>Whole script</source>
        <translation>整个脚本</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>实时</translation>
    </message>
    <message>
        <source>%1x slow motion</source>
        <translation>%1x 慢放</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Simulate with ODE: magnet forces from the force model, switched by the phase schedule</source>
        <translation>用 ODE 仿真：磁铁力取自力模型，按阶段时间表切换</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>尚未运行。</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>铰链角度（度）</translation>
    </message>
    <message>
        <source>force (N): &gt; 0 repels</source>
        <translation>力 (N)：&gt; 0 为排斥</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>环境</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Simulating...</source>
        <translation>正在仿真...</translation>
    </message>
    <message>
        <source>Step %1, cube %2: %3</source>
        <translation>第 %1 步，立方体 %2：%3</translation>
    </message>
    <message>
        <source>hinge angle</source>
        <translation>铰链角度</translation>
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
        <translation>步骤</translation>
    </message>
    <message>
        <source>Cube</source>
        <translation>立方体</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Swing (s)</source>
        <translation>摆动 (s)</translation>
    </message>
    <message>
        <source>Caught (s)</source>
        <translation>捕获 (s)</translation>
    </message>
    <message>
        <source>Caught: %1 of %2.</source>
        <translation>已捕获：%2 个中的 %1 个。</translation>
    </message>
    <message>
        <source>Force law</source>
        <translation>力定律</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874</source>
        <translation>论文的 mu = 874</translation>
    </message>
    <message>
        <source>Physical core</source>
        <translation>物理磁芯</translation>
    </message>
    <message>
        <source>The paper&apos;s mu = 874 holds at every current (the force grows with I^2); the physical core saturates, with nothing fitted (its force table takes a few seconds on the first run); a calibrated mu(I) comes from the Forces dock</source>
        <translation>论文的 mu = 874 在所有电流下成立（力按 I^2 增长）；物理磁芯会饱和，未作拟合（其力表首次运行需几秒）；校准的 mu(I) 来自力面板</translation>
    </message>
    <message>
        <source>Calibrated mu(I)</source>
        <translation>校准的 mu(I)</translation>
    </message>
    <message>
        <source>New measurements were loaded: calibrate again in the Forces dock to use mu(I); the paper&apos;s mu is chosen until then</source>
        <translation>已加载新的测量数据：请在“力”面板中重新标定以使用 mu(I)；在此之前使用论文的 mu</translation>
    </message>
</context>
<context>
    <name>evmc::app::Renderer</name>
    <message>
        <source>cannot create an OpenGL 3.3 core context</source>
        <translation>无法创建 OpenGL 3.3 核心上下文</translation>
    </message>
    <message>
        <source>cannot make the OpenGL context current</source>
        <translation>无法激活 OpenGL 上下文</translation>
    </message>
    <message>
        <source>the OpenGL shaders do not build: %1</source>
        <translation>OpenGL 着色器无法构建：%1</translation>
    </message>
</context>
<context>
    <name>evmc::app::SettingsDock</name>
    <message>
        <source>Show cube IDs</source>
        <translation>显示立方体 ID</translation>
    </message>
    <message>
        <source>Show magnet IDs and polarities</source>
        <translation>显示磁铁 ID 和极性</translation>
    </message>
    <message>
        <source>instant</source>
        <translation>即时</translation>
    </message>
    <message>
        <source>Animation speed:</source>
        <translation>动画速度：</translation>
    </message>
    <message>
        <source>Detailed (frame, connectors, magnets)</source>
        <translation>精细（框架、连接件、磁铁）</translation>
    </message>
    <message>
        <source>Proxy (plain cubes, fastest)</source>
        <translation>简化（普通立方体，最快）</translation>
    </message>
    <message>
        <source>Render fidelity:</source>
        <translation>渲染精度：</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>语言：</translation>
    </message>
    <message>
        <source>Show occupancy requirements</source>
        <translation>显示占用要求</translation>
    </message>
    <message>
        <source>For the maneuver under the mouse or the script&apos;s next one: green cells must be empty, amber cells occupied</source>
        <translation>针对鼠标下的机动或脚本的下一个机动：绿色单元必须为空，琥珀色单元必须被占用</translation>
    </message>
    <message>
        <source>A new language applies from the next start (the window offers to restart).</source>
        <translation>新语言将在下次启动时生效（窗口会提示重新启动）。</translation>
    </message>
    <message>
        <source>Detailed</source>
        <translation>详细</translation>
    </message>
    <message>
        <source>Proxy</source>
        <translation>简化</translation>
    </message>
</context>
<context>
    <name>evmc::app::Viewport</name>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>立方体 %1 绕 %2 %3</translation>
    </message>
    <message>
        <source>counter-clockwise</source>
        <translation>逆时针</translation>
    </message>
    <message>
        <source>clockwise</source>
        <translation>顺时针</translation>
    </message>
    <message>
        <source>%1: pivot (180 degrees) on cube %2</source>
        <translation>%1：以立方体 %2 为支点翻转（180 度）</translation>
    </message>
    <message>
        <source>%1: traversal (90 degrees) along cube %2 to cube %3</source>
        <translation>%1：沿立方体 %2 平移到立方体 %3（90 度）</translation>
    </message>
    <message>
        <source>%1: not possible: %2</source>
        <translation>%1：无法执行：%2</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝：%1</translation>
    </message>
    <message>
        <source>Pivot of cube %1 on cube %2</source>
        <translation>立方体 %1 以立方体 %2 为支点翻转</translation>
    </message>
    <message>
        <source>Traversal of cube %1 along cube %2</source>
        <translation>立方体 %1 沿立方体 %2 平移</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is not available: %1</source>
        <translation>OpenGL 3.3 不可用：%1</translation>
    </message>
    <message>
        <source>Cannot add a cube: %1</source>
        <translation>无法添加立方体：%1</translation>
    </message>
    <message>
        <source>Cannot remove cube %1: %2</source>
        <translation>无法移除立方体 %1：%2</translation>
    </message>
    <message>
        <source>Cube %1 at %2</source>
        <translation>立方体 %1 位于 %2</translation>
    </message>
    <message>
        <source>Cannot move the selection: %1</source>
        <translation>无法移动所选：%1</translation>
    </message>
    <message>
        <source>Cannot remove the selection: %1</source>
        <translation>无法移除所选：%1</translation>
    </message>
    <message>
        <source>%1 of cube %2, phase %3 of 3: %4</source>
        <translation>立方体 %2 的%1，第 %3/3 阶段：%4</translation>
    </message>
    <message>
        <source>Pivot</source>
        <translation>翻转</translation>
    </message>
    <message>
        <source>Traversal</source>
        <translation>平移</translation>
    </message>
    <message>
        <source>must be empty</source>
        <translation>必须为空</translation>
    </message>
    <message>
        <source>must be occupied</source>
        <translation>必须被占用</translation>
    </message>
    <message>
        <source>A run is being streamed: the view follows it.</source>
        <translation>正在发送运行：视图随之更新。</translation>
    </message>
    <message>
        <source>%1: recorded as step %2</source>
        <translation>%1：已录制为第 %2 步</translation>
    </message>
    <message>
        <source>%1: preview only, recording is off (the script is unchanged)</source>
        <translation>%1：仅预览，录制已关闭（脚本未改变）</translation>
    </message>
    <message>
        <source>Run stopped at step %1: every magnet off</source>
        <translation>运行在第 %1 步停止：所有磁铁关闭</translation>
    </message>
    <message>
        <source>target of the plan</source>
        <translation>规划目标</translation>
    </message>
</context>
<context>
    <name>evmc::app::cli::Text</name>
    <message>
        <source>Time the 3D renderer on N cubes and print milliseconds per frame</source>
        <translation>用 N 个立方体测试 3D 渲染器并输出每帧毫秒数</translation>
    </message>
    <message>
        <source>Validate a shape or script file and report every error</source>
        <translation>验证形状或脚本文件并报告所有错误</translation>
    </message>
    <message>
        <source>Decode a 16-bit command word</source>
        <translation>解码 16 位指令字</translation>
    </message>
    <message>
        <source>Encode a magnet command as a 16-bit word</source>
        <translation>将磁铁指令编码为 16 位字</translation>
    </message>
    <message>
        <source>Write a script&apos;s timed command schedule as a C header or CSV</source>
        <translation>将脚本的定时指令时间表写为 C 头文件或 CSV</translation>
    </message>
    <message>
        <source>Render a configuration to an image with the 3D renderer</source>
        <translation>用 3D 渲染器将构型渲染为图像</translation>
    </message>
    <message>
        <source>Replay a script and print every maneuver&apos;s magnet assignments</source>
        <translation>重放脚本并输出每个机动的磁铁分配</translation>
    </message>
    <message>
        <source>Stream a script to the transmitter over a serial port</source>
        <translation>通过串口将脚本流式发送到发射器</translation>
    </message>
    <message>
        <source>Usage: evmc [command] [options]</source>
        <translation>用法：evmc [command] [options]</translation>
    </message>
    <message>
        <source>Without a command, evmc opens the main window.</source>
        <translation>不带命令时，evmc 打开主窗口。</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>命令：</translation>
    </message>
    <message>
        <source>Run &apos;evmc &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>运行 &apos;evmc &lt;command&gt; --help&apos; 查看命令的选项。</translation>
    </message>
    <message>
        <source>Exit codes: 0 success, 1 illegal maneuver, 2 bad input, 3 run-time failure.</source>
        <translation>退出码：0 成功，1 非法机动，2 输入错误，3 运行时失败。</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in %1</source>
        <translation>
            <numerusform>%1 中有 %n 个错误</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>未知命令 &apos;%1&apos;</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s) in the coil file %1</source>
        <translation>
            <numerusform>线圈文件 %1 中有 %n 个错误</numerusform>
        </translation>
    </message>
    <message>
        <source>evmc coil info: the electromagnet&apos;s wire length, resistance, copper mass, inductance, time constant and power. Without --coil, the paper&apos;s coil (800 turns of 34 AWG on a 3.25 x 55.5 mm Fair-Rite 77 rod).</source>
        <translation>evmc coil info：电磁铁的导线长度、电阻、铜质量、电感、时间常数和功率。不带 --coil 时使用论文中的线圈（在 3.25 x 55.5 mm 的 Fair-Rite 77 磁棒上绕 800 匝 34 AWG 导线）。</translation>
    </message>
    <message>
        <source>The subcommand (info)</source>
        <translation>子命令 (info)</translation>
    </message>
    <message>
        <source>Coil file (JSON, see docs/forces.md)</source>
        <translation>线圈文件（JSON，参见 docs/forces.md）</translation>
    </message>
    <message>
        <source>Supply voltage for current and power (default: the drive current)</source>
        <translation>用于计算电流和功率的电源电压（默认：驱动电流）</translation>
    </message>
    <message>
        <source>usage: evmc coil info [--coil FILE] [--voltage V] (see &apos;evmc coil --help&apos;)</source>
        <translation>用法：evmc coil info [--coil FILE] [--voltage V]（参见 &apos;evmc coil --help&apos;）</translation>
    </message>
    <message>
        <source>--voltage &apos;%1&apos; is not a positive number of volts</source>
        <translation>--voltage &apos;%1&apos; 不是正的伏特数</translation>
    </message>
    <message>
        <source>Coil: %1 turns in %2 layer(s) of %3 AWG on a %4 mm x %5 mm core</source>
        <translation>线圈：在 %4 mm x %5 mm 磁芯上以 %3 AWG 导线绕 %1 匝，共 %2 层</translation>
    </message>
    <message>
        <source>wire: %1 mm copper, %2 mm insulated; pitch %3 mm; %4 turns per layer</source>
        <translation>导线：铜线径 %1 mm，含绝缘 %2 mm；节距 %3 mm；每层 %4 匝</translation>
    </message>
    <message>
        <source>winding: %1 mm long, filament radius %2 mm (first layer), outside radius %3 mm</source>
        <translation>绕组：长 %1 mm，细丝半径 %2 mm（第一层），外半径 %3 mm</translation>
    </message>
    <message>
        <source>Wire length: %1 m</source>
        <translation>导线长度：%1 m</translation>
    </message>
    <message>
        <source>Resistance (copper, 20 C): %1 ohm</source>
        <translation>电阻（铜，20 °C）：%1 Ω</translation>
    </message>
    <message>
        <source>(measured: %1 ohm)</source>
        <translation>（实测：%1 Ω）</translation>
    </message>
    <message>
        <source>Copper mass: %1 g</source>
        <translation>铜质量：%1 g</translation>
    </message>
    <message>
        <source>Inductance (Wheeler): air core %1 mH, with the rod %2 mH (estimate)</source>
        <translation>电感 (Wheeler)：空心 %1 mH，带磁棒 %2 mH（估计）</translation>
    </message>
    <message>
        <source>(measured: %1 mH)</source>
        <translation>（实测：%1 mH）</translation>
    </message>
    <message>
        <source>Time constant L/R: %1 ms (%2)</source>
        <translation>时间常数 L/R：%1 ms（%2）</translation>
    </message>
    <message>
        <source>measured L and R</source>
        <translation>实测的 L 和 R</translation>
    </message>
    <message>
        <source>estimated values</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>Core: demagnetizing factor %1, apparent permeability %2 (initial %3), saturation %4 T; effective mu for forces %5</source>
        <translation>磁芯：退磁因子 %1，表观磁导率 %2（初始 %3），饱和 %4 T；用于力计算的有效 mu %5</translation>
    </message>
    <message>
        <source>At %1 V: %2 A, %3 W (R = %4 ohm)</source>
        <translation>%1 V 时：%2 A，%3 W（R = %4 Ω）</translation>
    </message>
    <message>
        <source>At the drive current: %1 V for %2 A, %3 W (R = %4 ohm)</source>
        <translation>驱动电流下：%2 A 需 %1 V，%3 W（R = %4 Ω）</translation>
    </message>
    <message>
        <source>Steady state reached (99 %) after %1 ms</source>
        <translation>%1 ms 后达到稳态 (99 %)</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>注：%1</translation>
    </message>
    <message>
        <source>Usage: evmc encode CUBE MAGNET POLARITY</source>
        <translation>用法：evmc encode CUBE MAGNET POLARITY</translation>
    </message>
    <message>
        <source>Prints the 16-bit signed command word for cube ID 1..511, magnet ID 1..12 and polarity -1, 0 or +1.</source>
        <translation>输出立方体 ID 1..511、磁铁 ID 1..12 和极性 -1、0 或 +1 对应的 16 位有符号指令字。</translation>
    </message>
    <message>
        <source>encode takes three arguments: CUBE MAGNET POLARITY (see &apos;evmc encode --help&apos;)</source>
        <translation>encode 需要三个参数：CUBE MAGNET POLARITY（参见 &apos;evmc encode --help&apos;）</translation>
    </message>
    <message>
        <source>CUBE &apos;%1&apos; is not a cube ID in 1..%2</source>
        <translation>CUBE &apos;%1&apos; 不是 1..%2 之间的立方体 ID</translation>
    </message>
    <message>
        <source>MAGNET &apos;%1&apos; is not a magnet ID in 1..12</source>
        <translation>MAGNET &apos;%1&apos; 不是 1..12 之间的磁铁 ID</translation>
    </message>
    <message>
        <source>POLARITY &apos;%1&apos; is not -1, 0 or +1</source>
        <translation>POLARITY &apos;%1&apos; 不是 -1、0 或 +1</translation>
    </message>
    <message>
        <source>Usage: evmc decode VALUE</source>
        <translation>用法：evmc decode VALUE</translation>
    </message>
    <message>
        <source>Decodes a 16-bit command word, given as a signed decimal (-32768..32767) or as hex (0x0000..0xFFFF).</source>
        <translation>解码 16 位指令字，值以有符号十进制 (-32768..32767) 或十六进制 (0x0000..0xFFFF) 给出。</translation>
    </message>
    <message>
        <source>decode takes one argument: VALUE (see &apos;evmc decode --help&apos;)</source>
        <translation>decode 需要一个参数：VALUE（参见 &apos;evmc decode --help&apos;）</translation>
    </message>
    <message>
        <source>VALUE &apos;%1&apos; is not a 16-bit word (-32768..32767 or 0x0000..0xFFFF)</source>
        <translation>VALUE &apos;%1&apos; 不是 16 位字（-32768..32767 或 0x0000..0xFFFF）</translation>
    </message>
    <message>
        <source>invalid word: cube ID 0 in a magnet command</source>
        <translation>无效的字：磁铁指令中的立方体 ID 为 0</translation>
    </message>
    <message>
        <source>invalid word: magnet ID outside 1..12</source>
        <translation>无效的字：磁铁 ID 超出 1..12</translation>
    </message>
    <message>
        <source>invalid word: polarity code 2 is not defined</source>
        <translation>无效的字：极性代码 2 未定义</translation>
    </message>
    <message>
        <source>invalid word: unknown control opcode</source>
        <translation>无效的字：未知的控制操作码</translation>
    </message>
    <message>
        <source>invalid word: reserved bits are set</source>
        <translation>无效的字：保留位已置位</translation>
    </message>
    <message>
        <source>every cube</source>
        <translation>所有立方体</translation>
    </message>
    <message>
        <source>cube %1</source>
        <translation>立方体 %1</translation>
    </message>
    <message>
        <source>control %1 for %2</source>
        <translation>控制 %1，对象 %2</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3</source>
        <translation>立方体 %1 磁铁 %2 极性 %3</translation>
    </message>
    <message>
        <source>Writes the timed command schedule of a script: every magnet command in its message slot, as a C header (an array to flash into a microcontroller) or as CSV.</source>
        <translation>写出脚本的定时指令时间表：每条磁铁指令及其所在的消息时隙，格式为 C 头文件（可烧录到微控制器的数组）或 CSV。</translation>
    </message>
    <message>
        <source>Script file (.json)</source>
        <translation>脚本文件 (.json)</translation>
    </message>
    <message>
        <source>c-header or csv</source>
        <translation>c-header 或 csv</translation>
    </message>
    <message>
        <source>Write to OUT instead of the standard output</source>
        <translation>写入 OUT 而不是标准输出</translation>
    </message>
    <message>
        <source>Message slot in ms (default 20)</source>
        <translation>消息时隙，单位 ms（默认 20）</translation>
    </message>
    <message>
        <source>export-commands takes one FILE (see &apos;evmc export-commands --help&apos;)</source>
        <translation>export-commands 需要一个 FILE（参见 &apos;evmc export-commands --help&apos;）</translation>
    </message>
    <message>
        <source>--format c-header|csv is required</source>
        <translation>必须指定 --format c-header|csv</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not c-header or csv</source>
        <translation>--format &apos;%1&apos; 既不是 c-header 也不是 csv</translation>
    </message>
    <message>
        <source>--slot-ms &apos;%1&apos; is not a number from %2 to 255</source>
        <translation>--slot-ms &apos;%1&apos; 不是 %2 到 255 之间的数</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Coil file (JSON; default: the paper&apos;s coil)</source>
        <translation>线圈文件（JSON；默认：论文中的线圈）</translation>
    </message>
    <message>
        <source>edge (side by side, as in a cube edge; default) or coaxial</source>
        <translation>edge（并排，如立方体的棱边上；默认）或 coaxial</translation>
    </message>
    <message>
        <source>loops (semi-analytic, default) or ampere (the paper&apos;s sum)</source>
        <translation>loops（半解析，默认）或 ampere（论文的求和）</translation>
    </message>
    <message>
        <source>Ampere elements per coil (default 8000, the paper&apos;s)</source>
        <translation>每个线圈的安培元数（默认 8000，与论文相同）</translation>
    </message>
    <message>
        <source>helix (default) or loops: the wire path</source>
        <translation>helix（默认）或 loops：导线路径</translation>
    </message>
    <message>
        <source>mu (the paper&apos;s effective permeability; default), physical or air</source>
        <translation>mu（论文中的有效磁导率；默认）、physical 或 air</translation>
    </message>
    <message>
        <source>Constant effective permeability (default: the coil&apos;s, 874)</source>
        <translation>恒定有效磁导率（默认：线圈的值，874）</translation>
    </message>
    <message>
        <source>mu(I) from a fit.json written by &apos;evmc forces calibrate&apos;</source>
        <translation>来自 &apos;evmc forces calibrate&apos; 写出的 fit.json 的 mu(I)</translation>
    </message>
    <message>
        <source>Threads (default: all cores)</source>
        <translation>线程数（默认：所有核心）</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>无法打开 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>%1: no &quot;coefficients&quot; array (a fit.json from &apos;evmc forces calibrate&apos;)</source>
        <translation>%1：没有 &quot;coefficients&quot; 数组（应为 &apos;evmc forces calibrate&apos; 生成的 fit.json）</translation>
    </message>
    <message>
        <source>%1:%2:%3: not valid JSON: %4</source>
        <translation>%1:%2:%3：不是有效的 JSON：%4</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: expected a number</source>
        <translation>%1:%2:%3：coefficients：应为数字</translation>
    </message>
    <message>
        <source>--arrangement &apos;%1&apos; is not edge or coaxial</source>
        <translation>--arrangement &apos;%1&apos; 既不是 edge 也不是 coaxial</translation>
    </message>
    <message>
        <source>--method &apos;%1&apos; is not loops or ampere</source>
        <translation>--method &apos;%1&apos; 既不是 loops 也不是 ampere</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu, physical or air</source>
        <translation>--core &apos;%1&apos; 不是 mu、physical 或 air</translation>
    </message>
    <message>
        <source>--filament &apos;%1&apos; is not helix or loops</source>
        <translation>--filament &apos;%1&apos; 既不是 helix 也不是 loops</translation>
    </message>
    <message>
        <source>--threads &apos;%1&apos; is not a number of 0..256</source>
        <translation>--threads &apos;%1&apos; 不是 0..256 之间的数</translation>
    </message>
    <message>
        <source>give --mu or --fit, not both</source>
        <translation>请指定 --mu 或 --fit，不要同时指定</translation>
    </message>
    <message>
        <source>at a gap of %1 mm: %2</source>
        <translation>间隙 %1 mm 处：%2</translation>
    </message>
    <message>
        <source>Force between two coils over a range of gaps at one current (both coils at that current, like polarities). force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>在单一电流下计算两线圈间的力随间隙的变化（两线圈电流相同，极性相同）。force_N 沿线圈 1 指向线圈 2 的连线：正值为排斥。</translation>
    </message>
    <message>
        <source>Gaps in mm: FROM:TO:STEP or a list (default 0.5:20:0.5)</source>
        <translation>间隙，单位 mm：FROM:TO:STEP 或列表（默认 0.5:20:0.5）</translation>
    </message>
    <message>
        <source>Current in A (default: the coil&apos;s, 1.2)</source>
        <translation>电流，单位 A（默认：线圈的值，1.2）</translation>
    </message>
    <message>
        <source>CSV output (default: standard output)</source>
        <translation>CSV 输出（默认：标准输出）</translation>
    </message>
    <message>
        <source>Plot of force against gap (.png or .pdf)</source>
        <translation>力随间隙变化的曲线图（.png 或 .pdf）</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not FROM:TO:STEP or a list of millimetres</source>
        <translation>--gap &apos;%1&apos; 既不是 FROM:TO:STEP 也不是毫米数列表</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not a number of amperes</source>
        <translation>--current &apos;%1&apos; 不是安培数</translation>
    </message>
    <message numerus="yes">
        <source>%n gap(s) by the %1 method in %2 s; wrote %3</source>
        <translation>
            <numerusform>用 %1 方法在 %2 s 内计算了 %n 个间隙；已写入 %3</numerusform>
        </translation>
    </message>
    <message>
        <source>Force between two coils (%1, %2 A, core: %3)</source>
        <translation>两线圈间的力（%1，%2 A，磁芯：%3）</translation>
    </message>
    <message>
        <source>gap (mm)</source>
        <translation>间隙 (mm)</translation>
    </message>
    <message>
        <source>force (mN, &gt; 0 repels)</source>
        <translation>力（mN，&gt; 0 为排斥）</translation>
    </message>
    <message>
        <source>%1 method</source>
        <translation>%1 方法</translation>
    </message>
    <message>
        <source>Builds (or confirms up to date) a cached force table over gap x current, which the physics preview interpolates. Like polarities; force along coil 1 -&gt; coil 2.</source>
        <translation>构建（或确认已是最新的）间隙 x 电流的缓存力表，供物理预览插值使用。极性相同；力沿线圈 1 -&gt; 线圈 2 方向。</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5:20:0.5)</source>
        <translation>间隙，单位 mm（默认 0.5:20:0.5）</translation>
    </message>
    <message>
        <source>Currents in A (default 0:1.2:0.05)</source>
        <translation>电流，单位 A（默认 0:1.2:0.05）</translation>
    </message>
    <message>
        <source>The table file (CSV)</source>
        <translation>表文件 (CSV)</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; needs at least two gaps in millimetres</source>
        <translation>--gap &apos;%1&apos; 至少需要两个以毫米为单位的间隙</translation>
    </message>
    <message>
        <source>--current &apos;%1&apos; is not FROM:TO:STEP or a list of amperes</source>
        <translation>--current &apos;%1&apos; 既不是 FROM:TO:STEP 也不是安培数列表</translation>
    </message>
    <message>
        <source>forces table needs --out FILE</source>
        <translation>forces table 需要 --out FILE</translation>
    </message>
    <message>
        <source>cannot save the table: %1</source>
        <translation>无法保存表：%1</translation>
    </message>
    <message>
        <source>Built %1 (%2 gaps x %3 currents) in %4 s</source>
        <translation>已构建 %1（%2 个间隙 x %3 个电流），用时 %4 s</translation>
    </message>
    <message>
        <source>%1 is up to date (%2 gaps x %3 currents); checked in %4 s</source>
        <translation>%1 已是最新（%2 个间隙 x %3 个电流）；检查用时 %4 s</translation>
    </message>
    <message>
        <source>Usage: evmc forces &lt;subcommand&gt; [options] (&apos;evmc forces &lt;subcommand&gt; --help&apos; for its options)</source>
        <translation>用法：evmc forces &lt;subcommand&gt; [options]（用 &apos;evmc forces &lt;subcommand&gt; --help&apos; 查看其选项）</translation>
    </message>
    <message>
        <source>force over a range of gaps at one current (CSV, plot)</source>
        <translation>单一电流下力随间隙的变化（CSV，曲线图）</translation>
    </message>
    <message>
        <source>fit mu(I) to measured forces (CSV: current_A, gap_mm, force_N, trial)</source>
        <translation>用实测力拟合 mu(I)（CSV：current_A, gap_mm, force_N, trial）</translation>
    </message>
    <message>
        <source>the Ampere sum against the loop method at 10, 40, 160 elements per turn</source>
        <translation>每匝 10、40、160 个元时安培求和与环路法的对比</translation>
    </message>
    <message>
        <source>build the cached gap x current force table the preview reads</source>
        <translation>构建供预览读取的间隙 x 电流缓存力表</translation>
    </message>
    <message>
        <source>write a synthetic measurement file for trying calibrate</source>
        <translation>写出用于试用 calibrate 的合成测量文件</translation>
    </message>
    <message>
        <source>Image file to write (PNG, JPEG, ...).</source>
        <translation>要写入的图像文件（PNG、JPEG 等）。</translation>
    </message>
    <message>
        <source>Image size, default 1024x768.</source>
        <translation>图像尺寸，默认 1024x768。</translation>
    </message>
    <message>
        <source>Label every cube with its ID.</source>
        <translation>为每个立方体标注其 ID。</translation>
    </message>
    <message>
        <source>Label the magnets with their IDs.</source>
        <translation>为磁铁标注其 ID。</translation>
    </message>
    <message>
        <source>proxy or detailed (default).</source>
        <translation>proxy 或 detailed（默认）。</translation>
    </message>
    <message>
        <source>Usage: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</source>
        <translation>用法：evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]</translation>
    </message>
    <message>
        <source>Renders a project, script or shape with the application&apos;s renderer (needs a display, e.g. xvfb-run).</source>
        <translation>用应用程序的渲染器渲染项目、脚本或形状（需要显示环境，例如 xvfb-run）。</translation>
    </message>
    <message>
        <source>render takes one FILE (see &apos;evmc render --help&apos;)</source>
        <translation>render 需要一个 FILE（参见 &apos;evmc render --help&apos;）</translation>
    </message>
    <message>
        <source>render needs --out IMAGE</source>
        <translation>render 需要 --out IMAGE</translation>
    </message>
    <message>
        <source>--size &apos;%1&apos; is not WxH with each side in 16..8192</source>
        <translation>--size &apos;%1&apos; 不是每边在 16..8192 之间的 WxH</translation>
    </message>
    <message>
        <source>--fidelity &apos;%1&apos; is neither proxy nor detailed</source>
        <translation>--fidelity &apos;%1&apos; 既不是 proxy 也不是 detailed</translation>
    </message>
    <message>
        <source>cannot tell the image format of &apos;%1&apos; (use .png, .jpg, ...)</source>
        <translation>无法判断 &apos;%1&apos; 的图像格式（请使用 .png、.jpg 等）</translation>
    </message>
    <message numerus="yes">
        <source>wrote %1 (%2x%3, %n cube(s))</source>
        <translation>
            <numerusform>已写入 %1（%2x%3，%n 个立方体）</numerusform>
        </translation>
    </message>
    <message>
        <source>Number of cubes (a solid block), default 1000.</source>
        <translation>立方体数量（实心块），默认 1000。</translation>
    </message>
    <message>
        <source>Frames to time, default 100.</source>
        <translation>计时的帧数，默认 100。</translation>
    </message>
    <message>
        <source>Frame size, default 1280x800.</source>
        <translation>帧尺寸，默认 1280x800。</translation>
    </message>
    <message>
        <source>--cubes &apos;%1&apos; is not a number in 1..1000000</source>
        <translation>--cubes &apos;%1&apos; 不是 1..1000000 之间的数</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not a number in 1..100000</source>
        <translation>--frames &apos;%1&apos; 不是 1..100000 之间的数</translation>
    </message>
    <message>
        <source>cube %1 magnet %2 polarity %3 duty %4 (%5)</source>
        <translation>立方体 %1 磁铁 %2 极性 %3 占空比 %4（%5）</translation>
    </message>
    <message>
        <source>word %1 (%2)</source>
        <translation>字 %1（%2）</translation>
    </message>
    <message>
        <source>no word: cube ID above 511</source>
        <translation>无对应字：立方体 ID 大于 511</translation>
    </message>
    <message>
        <source>pivot (180 degrees)</source>
        <translation>翻转（180 度）</translation>
    </message>
    <message>
        <source>traversal (90 degrees)</source>
        <translation>平移（90 度）</translation>
    </message>
    <message>
        <source>cube %1 about %2 %3</source>
        <translation>立方体 %1 绕 %2 %3</translation>
    </message>
    <message>
        <source>on cube %1</source>
        <translation>以立方体 %1 为支点</translation>
    </message>
    <message>
        <source>Replays a script on the motion rules and prints, per maneuver, the request, the resolved kind, pivot and destination cells, and each phase&apos;s magnet assignments with their encoded commands. An illegal step is reported with its number after the steps that ran; the exit code is then 1.</source>
        <translation>按运动规则重放脚本，并为每个机动输出请求、解析出的类型、翻转单元和目标单元，以及各阶段的磁铁分配及其编码指令。非法步骤会在已执行的步骤之后连同其编号一起报告；此时退出码为 1。</translation>
    </message>
    <message>
        <source>Script (.json) or shape (.json, .csv) file</source>
        <translation>脚本 (.json) 或形状 (.json, .csv) 文件</translation>
    </message>
    <message>
        <source>Output format: text, json or csv (default text)</source>
        <translation>输出格式：text、json 或 csv（默认 text）</translation>
    </message>
    <message>
        <source>run-script takes one FILE (see &apos;evmc run-script --help&apos;)</source>
        <translation>run-script 需要一个 FILE（参见 &apos;evmc run-script --help&apos;）</translation>
    </message>
    <message>
        <source>--format &apos;%1&apos; is not text, json or csv</source>
        <translation>--format &apos;%1&apos; 不是 text、json 或 csv</translation>
    </message>
    <message>
        <source>step %1 (%2, line %3) is illegal: %4</source>
        <translation>第 %1 步（%2，第 %3 行）非法：%4</translation>
    </message>
    <message>
        <source>Script: %1 (%2 cubes, %3 maneuvers)</source>
        <translation>脚本：%1（%2 个立方体，%3 个机动）</translation>
    </message>
    <message>
        <source>Step %1 at %2 s: %3</source>
        <translation>第 %1 步，%2 s：%3</translation>
    </message>
    <message>
        <source>%1 on cube %2 (pivot cell %3), caught by cube %4; cell %5 -&gt; %6</source>
        <translation>以立方体 %2 为支点的%1（翻转单元 %3），由立方体 %4 捕获；单元 %5 -&gt; %6</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1（%2 s）</translation>
    </message>
    <message>
        <source>Release (all off)</source>
        <translation>释放（全部关闭）</translation>
    </message>
    <message>
        <source>%1 of %2 maneuvers ran, %3 s in all.</source>
        <translation>已执行 %2 个机动中的 %1 个，共 %3 s。</translation>
    </message>
    <message>
        <source>Usage: evmc check FILE...</source>
        <translation>用法：evmc check FILE...</translation>
    </message>
    <message>
        <source>Validates shape and script files (.json, .csv) and reports every error with its file, line, column and field. A script is also replayed, so an illegal maneuver is reported too.</source>
        <translation>验证形状和脚本文件（.json、.csv），并报告每个错误及其文件、行、列和字段。脚本还会被重放，因此非法机动也会被报告。</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n error(s)</source>
        <translation>
            <numerusform>%1：%n 个错误</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: step %2 of %3 is illegal</source>
        <translation>%1：第 %2 步（共 %3 步）非法</translation>
    </message>
    <message>
        <source>%1: OK (%2 cubes, %3 maneuvers)</source>
        <translation>%1：OK（%2 个立方体，%3 个机动）</translation>
    </message>
    <message>
        <source>Serial port or pty path</source>
        <translation>串口或 pty 路径</translation>
    </message>
    <message>
        <source>Start at once instead of waiting for the button</source>
        <translation>立即启动，不等待按钮</translation>
    </message>
    <message>
        <source>Write every frame sent and received, with times, to FILE</source>
        <translation>将收发的每一帧连同时间写入 FILE</translation>
    </message>
    <message>
        <source>Baud rate (default 115200)</source>
        <translation>波特率（默认 115200）</translation>
    </message>
    <message>
        <source>Send only maneuver N (1-based)</source>
        <translation>仅发送第 N 个机动（从 1 开始）</translation>
    </message>
    <message>
        <source>Leave DTR low (no reset of a Nano on open)</source>
        <translation>保持 DTR 为低（打开时不复位 Nano）</translation>
    </message>
    <message>
        <source>Seconds to wait for the first answer (default 4)</source>
        <translation>等待首次应答的秒数（默认 4）</translation>
    </message>
    <message>
        <source>stream needs --port PATH and --script FILE (see &apos;evmc stream --help&apos;)</source>
        <translation>stream 需要 --port PATH 和 --script FILE（参见 &apos;evmc stream --help&apos;）</translation>
    </message>
    <message>
        <source>--baud &apos;%1&apos; is not a positive number</source>
        <translation>--baud &apos;%1&apos; 不是正数</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step number (1, 2, ...)</source>
        <translation>--step &apos;%1&apos; 不是步骤编号（1、2、...）</translation>
    </message>
    <message>
        <source>--boot-wait &apos;%1&apos; is not a number of seconds up to 60</source>
        <translation>--boot-wait &apos;%1&apos; 不是不超过 60 的秒数</translation>
    </message>
    <message>
        <source>%1: the script has no magnet commands to send</source>
        <translation>%1：脚本中没有要发送的磁铁指令</translation>
    </message>
    <message>
        <source>Transmitter on %1 answered; sending %2 commands in %3 slots of %4 ms (%5 s).</source>
        <translation>%1 上的发射器已应答；正在以 %3 个 %4 ms 时隙发送 %2 条指令（%5 s）。</translation>
    </message>
    <message>
        <source>Armed: press the transmitter&apos;s trigger button to start.</source>
        <translation>已待发：按下发射器的触发按钮开始。</translation>
    </message>
    <message>
        <source>slot %1 of %2, %3 of %4 commands uploaded</source>
        <translation>时隙 %1/%2，已上传 %3/%4 条指令</translation>
    </message>
    <message>
        <source>interrupted: aborting, every magnet off</source>
        <translation>已中断：正在中止，关闭所有磁铁</translation>
    </message>
    <message>
        <source>measured mean +- 1 SD</source>
        <translation>实测均值 ± 1 SD</translation>
    </message>
    <message>
        <source>measured (raw)</source>
        <translation>实测（原始数据）</translation>
    </message>
    <message>
        <source>plot file &apos;%1&apos; must end in .png or .pdf</source>
        <translation>曲线图文件 &apos;%1&apos; 必须以 .png 或 .pdf 结尾</translation>
    </message>
    <message>
        <source>no display: this command needs an X or Wayland display for OpenGL (for example run it under xvfb-run)</source>
        <translation>没有显示环境：此命令需要 X 或 Wayland 显示环境以使用 OpenGL（例如在 xvfb-run 下运行）</translation>
    </message>
    <message>
        <source>Show an electromagnet coil&apos;s resistance, wire length, mass, power and time constant</source>
        <translation>显示电磁铁线圈的电阻、导线长度、质量、功率和时间常数</translation>
    </message>
    <message>
        <source>Least-squares fit of the effective permeability mu(I) = c0 + c1 I + ... to measured forces (CSV columns current_A, gap_mm, force_N, trial; force_N the magnitude), with residuals, compared with the physical core model. The air-core force comes from --method (default loops).</source>
        <translation>用最小二乘法将有效磁导率 mu(I) = c0 + c1 I + ... 拟合到实测力（CSV 列 current_A, gap_mm, force_N, trial；force_N 为大小），给出残差，并与物理磁芯模型比较。空心力由 --method 计算（默认 loops）。</translation>
    </message>
    <message>
        <source>Measured forces</source>
        <translation>实测力</translation>
    </message>
    <message>
        <source>Degree of mu(I) (default 2)</source>
        <translation>mu(I) 的次数（默认 2）</translation>
    </message>
    <message>
        <source>The fit (JSON; &apos;forces sweep --fit&apos; reads it)</source>
        <translation>拟合结果（JSON；由 &apos;forces sweep --fit&apos; 读取）</translation>
    </message>
    <message>
        <source>Plot like the paper&apos;s force figure (.png or .pdf)</source>
        <translation>类似论文中力图的曲线图（.png 或 .pdf）</translation>
    </message>
    <message>
        <source>forces calibrate takes one MEASURED.csv</source>
        <translation>forces calibrate 需要一个 MEASURED.csv</translation>
    </message>
    <message>
        <source>--degree &apos;%1&apos; is not a whole number of 0..6</source>
        <translation>--degree &apos;%1&apos; 不是 0..6 之间的整数</translation>
    </message>
    <message>
        <source>%1: %2 rows, %3 currents</source>
        <translation>%1：%2 行，%3 个电流值</translation>
    </message>
    <message>
        <source>mu(I) = %1</source>
        <translation>mu(I) = %1</translation>
    </message>
    <message>
        <source>Weighted least squares: each row by 1 / sigma_N^2, its stated uncertainty</source>
        <translation>加权最小二乘：每行按其给出的不确定度以 1 / sigma_N^2 加权</translation>
    </message>
    <message>
        <source>mu(%1 A) = %2; rms residual %3 mN; R^2 = %4</source>
        <translation>mu(%1 A) = %2；残差均方根 %3 mN；R^2 = %4</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <source>Force vs current at %1 mm</source>
        <translation>%1 mm 处力随电流的变化</translation>
    </message>
    <message>
        <source>current (A)</source>
        <translation>电流 (A)</translation>
    </message>
    <message>
        <source>Force vs gap at %1 A</source>
        <translation>%1 A 时力随间隙的变化</translation>
    </message>
    <message>
        <source>force (mN)</source>
        <translation>力 (mN)</translation>
    </message>
    <message>
        <source>fitted mu(I)</source>
        <translation>拟合的 mu(I)</translation>
    </message>
    <message>
        <source>physical core model</source>
        <translation>物理磁芯模型</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against the semi-analytic loop method at several elements per turn (air core, like polarities, 1 A). The paper used 10 per turn; 160 per turn on the paper&apos;s coil sums 16 billion pairs per gap and takes seconds.</source>
        <translation>在每匝多种元数下，将论文的安培求和与半解析环路法进行对比（空心，极性相同，1 A）。论文使用每匝 10 个元；在论文的线圈上每匝 160 个元时，每个间隙需求和 160 亿对，耗时数秒。</translation>
    </message>
    <message>
        <source>Gaps in mm (default 0.5,1,2,5,10,20)</source>
        <translation>间隙，单位 mm（默认 0.5,1,2,5,10,20）</translation>
    </message>
    <message>
        <source>Elements per turn (default 10,40,160)</source>
        <translation>每匝元数（默认 10,40,160）</translation>
    </message>
    <message>
        <source>CSV output</source>
        <translation>CSV 输出</translation>
    </message>
    <message>
        <source>Plot of the error against elements per turn (.png or .pdf)</source>
        <translation>误差随每匝元数变化的曲线图（.png 或 .pdf）</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a list of whole numbers</source>
        <translation>--per-turn &apos;%1&apos; 不是整数列表</translation>
    </message>
    <message>
        <source>--per-turn %1: need whole numbers of 3 or more, at most 2 million elements per coil</source>
        <translation>--per-turn %1：需要不小于 3 的整数，每个线圈最多 200 万个元</translation>
    </message>
    <message>
        <source>gap_mm      loops_N</source>
        <translation>gap_mm      loops_N</translation>
    </message>
    <message>
        <source>   %1/turn: error</source>
        <translation>   %1/匝：误差</translation>
    </message>
    <message>
        <source>gap %1 mm</source>
        <translation>间隙 %1 mm</translation>
    </message>
    <message>
        <source>(the paper: 10 elements per turn)</source>
        <translation>（论文：每匝 10 个元）</translation>
    </message>
    <message>
        <source>Ampere sum against the loop method</source>
        <translation>安培求和与环路法的对比</translation>
    </message>
    <message>
        <source>elements per turn</source>
        <translation>每匝元数</translation>
    </message>
    <message>
        <source>|error| (%)</source>
        <translation>|误差| (%)</translation>
    </message>
    <message>
        <source>the paper: 10 per turn</source>
        <translation>论文：每匝 10 个</translation>
    </message>
    <message>
        <source>Random seed (default 1)</source>
        <translation>随机种子（默认 1）</translation>
    </message>
    <message>
        <source>Relative noise SD (default 0.03)</source>
        <translation>相对噪声 SD（默认 0.03）</translation>
    </message>
    <message>
        <source>Absolute noise SD in N (default 2e-5)</source>
        <translation>绝对噪声 SD，单位 N（默认 2e-5）</translation>
    </message>
    <message>
        <source>--seed, --noise and --floor take non-negative numbers</source>
        <translation>--seed、--noise 和 --floor 需要非负数</translation>
    </message>
    <message>
        <source>forces synthesize needs --out FILE</source>
        <translation>forces synthesize 需要 --out FILE</translation>
    </message>
    <message>
        <source>Wrote %1 (synthetic)</source>
        <translation>已写入 %1（合成数据）</translation>
    </message>
    <message>
        <source>Simulate a script&apos;s maneuvers physically (ODE, magnet forces) and report the outcome</source>
        <translation>对脚本中的机动进行物理仿真（ODE，磁铁力）并报告结果</translation>
    </message>
    <message>
        <source>Monte Carlo, %1: %2 trials per maneuver type, misalignment up to %3 mm, current x %4</source>
        <translation>蒙特卡洛，%1：每种机动 %2 次试验，错位最大 %3 mm，电流 x %4</translation>
    </message>
    <message>
        <source>%1/%2 caught (%3 %)</source>
        <translation>%1/%2 已捕获（%3 %）</translation>
    </message>
    <message>
        <source>Simulates a script&apos;s maneuvers physically (ODE rigid bodies driven by the magnet forces of the force model, switched by the phase schedule) and reports per maneuver whether the cube was caught, or why not, and how long it took. Exit code 3 when a maneuver fails.</source>
        <translation>对脚本中的机动进行物理仿真（由力模型的磁铁力驱动、按阶段时间表切换的 ODE 刚体），并为每个机动报告立方体是否被捕获、未被捕获的原因以及所用时间。机动失败时退出码为 3。</translation>
    </message>
    <message>
        <source>Script (.json)</source>
        <translation>脚本 (.json)</translation>
    </message>
    <message>
        <source>Simulate only step K (1-based)</source>
        <translation>仅仿真第 K 步（从 1 开始）</translation>
    </message>
    <message>
        <source>Simulate every step (the default)</source>
        <translation>仿真所有步骤（默认）</translation>
    </message>
    <message>
        <source>Environment: microgravity, airtable or gravity (default microgravity)</source>
        <translation>环境：microgravity、airtable 或 gravity（默认 microgravity）</translation>
    </message>
    <message>
        <source>Cubes not in a maneuver: free, anchored or auto (free up to 3 cubes; default)</source>
        <translation>不参与机动的立方体：free、anchored 或 auto（不超过 3 个立方体时为 free；默认）</translation>
    </message>
    <message>
        <source>Write the telemetry as CSV</source>
        <translation>将遥测数据写为 CSV</translation>
    </message>
    <message>
        <source>Plot hinge angle over time (.png or .pdf)</source>
        <translation>铰链角度随时间变化的曲线图（.png 或 .pdf）</translation>
    </message>
    <message>
        <source>Monte Carlo success rates with N trials per maneuver type</source>
        <translation>每种机动 N 次试验的蒙特卡洛成功率</translation>
    </message>
    <message>
        <source>Largest magnet misalignment, mm (default 0.6; --margins)</source>
        <translation>磁铁最大错位，mm（默认 0.6；用于 --margins）</translation>
    </message>
    <message>
        <source>Scale every magnet current (default 1)</source>
        <translation>所有磁铁电流的缩放系数（默认 1）</translation>
    </message>
    <message>
        <source>Also run the 2-link pendulum model and compare angles</source>
        <translation>同时运行双连杆摆模型并比较角度</translation>
    </message>
    <message>
        <source>--env &apos;%1&apos; is not microgravity, airtable or gravity</source>
        <translation>--env &apos;%1&apos; 不是 microgravity、airtable 或 gravity</translation>
    </message>
    <message>
        <source>--structure &apos;%1&apos; is not free, anchored or auto</source>
        <translation>--structure &apos;%1&apos; 不是 free、anchored 或 auto</translation>
    </message>
    <message>
        <source>--current-scale &apos;%1&apos; is not a number from 0 to 2</source>
        <translation>--current-scale &apos;%1&apos; 不是 0 到 2 之间的数</translation>
    </message>
    <message>
        <source>--launch-pulse &apos;%1&apos; is not a duration in seconds (0 to 10)</source>
        <translation>--launch-pulse &apos;%1&apos; 不是以秒为单位的时长（0 到 10）</translation>
    </message>
    <message>
        <source>--margins &apos;%1&apos; is not a number of trials (1 to 100000)</source>
        <translation>--margins &apos;%1&apos; 不是试验次数（1 到 100000）</translation>
    </message>
    <message>
        <source>--misalignment-mm &apos;%1&apos; is not a length from 0 to 5 mm</source>
        <translation>--misalignment-mm &apos;%1&apos; 不是 0 到 5 mm 之间的长度</translation>
    </message>
    <message>
        <source>simulate takes one FILE, or --paper-table or --margins N (see &apos;evmc simulate --help&apos;)</source>
        <translation>simulate 需要一个 FILE，或 --paper-table，或 --margins N（参见 &apos;evmc simulate --help&apos;）</translation>
    </message>
    <message>
        <source>--step and --all exclude each other</source>
        <translation>--step 与 --all 互斥</translation>
    </message>
    <message>
        <source>--step &apos;%1&apos; is not a step of %2 (1 to %3)</source>
        <translation>--step &apos;%1&apos; 不是 %2 中的步骤（1 到 %3）</translation>
    </message>
    <message>
        <source>%1: %2 cubes, %3, %4 step(s) simulated</source>
        <translation>%1：%2 个立方体，%3，已仿真 %4 步</translation>
    </message>
    <message>
        <source>step %1: cube %2 %3: %4</source>
        <translation>第 %1 步：立方体 %2 %3：%4</translation>
    </message>
    <message>
        <source>caught at %1 s (swing %2 s, arrived at %3 deg/s)</source>
        <translation>在 %1 s 时捕获（摆动 %2 s，到达时 %3 °/s）</translation>
    </message>
    <message>
        <source>%1 s simulated in %2 s (real-time factor %3)</source>
        <translation>在 %2 s 内仿真了 %1 s（实时因子 %3）</translation>
    </message>
    <message>
        <source>pendulum: %1</source>
        <translation>摆：%1</translation>
    </message>
    <message>
        <source>2-link pendulum: arrives at %1 s (ODE %2 s); angle RMS difference %3 deg over %4 samples</source>
        <translation>双连杆摆：在 %1 s 时到达（ODE %2 s）；%4 个样本上的角度均方根差 %3°</translation>
    </message>
    <message>
        <source>Hinge angle: %1</source>
        <translation>铰链角度：%1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>hinge angle (degrees)</source>
        <translation>铰链角度（度）</translation>
    </message>
    <message>
        <source>Plan maneuvers from a start shape to a target shape (or a SpOC-3 problem)</source>
        <translation>规划从起始形状到目标形状的机动（或 SpOC-3 问题）</translation>
    </message>
    <message>
        <source>--elements &apos;%1&apos; is not a whole number of 3 to 2,000,000</source>
        <translation>--elements &apos;%1&apos; 不是 3 到 2,000,000 之间的整数</translation>
    </message>
    <message>
        <source>Measurements to draw on the plot (CSV as for calibrate; rows at --current)</source>
        <translation>要绘制在曲线图上的测量值（CSV 格式同 calibrate；取 --current 对应的行）</translation>
    </message>
    <message>
        <source>note: %1 has no rows at %2 A</source>
        <translation>注意：%1 中没有 %2 A 的行</translation>
    </message>
    <message>
        <source>force (mN; measured: magnitude)</source>
        <translation>力（mN；实测值为大小）</translation>
    </message>
    <message>
        <source>reached the target</source>
        <translation>已到达目标</translation>
    </message>
    <message>
        <source>stopped at the move cap</source>
        <translation>在步数上限处停止</translation>
    </message>
    <message>
        <source>stuck: found no legal way on</source>
        <translation>卡住：找不到可继续的合法走法</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>输入错误</translation>
    </message>
    <message>
        <source>Target placed at translation %1</source>
        <translation>目标放置于平移量 %1 处</translation>
    </message>
    <message>
        <source>Parallel: %1 rounds for %2 maneuvers (at most %3 at once); %4 radio messages at 20 ms; %5 s one by one, %6 s in rounds</source>
        <translation>并行：%2 个机动分 %1 轮执行（同时最多 %3 个）；%4 条 20 ms 无线消息；逐个执行 %5 s，分轮执行 %6 s</translation>
    </message>
    <message>
        <source>Plans maneuvers from a start configuration to a target shape with the same number of cubes. Every maneuver is legal under the motion rules and the cubes stay face-connected. The plan is written as a script. Exit code 0 when the plan reaches the target, 3 when it stops short (the script is still written and the overlap reported).</source>
        <translation>规划从起始构型到具有相同立方体数量的目标形状的机动。每个机动都符合运动规则，且立方体始终保持面相连。规划结果写为脚本。规划到达目标时退出码为 0，未能到达时为 3（脚本仍会写出，并报告重合情况）。</translation>
    </message>
    <message>
        <source>Start shape or script (its initial cubes)</source>
        <translation>起始形状或脚本（取其初始立方体）</translation>
    </message>
    <message>
        <source>Target shape</source>
        <translation>目标形状</translation>
    </message>
    <message>
        <source>Place the target where it overlaps the start most</source>
        <translation>将目标放置在与起始形状重合最多的位置</translation>
    </message>
    <message>
        <source>A target cell needs a cube of its type</source>
        <translation>目标单元需要相同类型的立方体</translation>
    </message>
    <message>
        <source>At most N maneuvers</source>
        <translation>最多 N 个机动</translation>
    </message>
    <message>
        <source>Write the plan as a script to FILE</source>
        <translation>将规划结果作为脚本写入 FILE</translation>
    </message>
    <message>
        <source>Plan a SpOC-3 problem (DIR with initial.csv, target.csv)</source>
        <translation>规划 SpOC-3 问题（DIR 中含 initial.csv、target.csv）</translation>
    </message>
    <message>
        <source>Write SpOC-3&apos;s decision vector to FILE</source>
        <translation>将 SpOC-3 的决策向量写入 FILE</translation>
    </message>
    <message>
        <source>plan takes no positional arguments (see &apos;evmc plan --help&apos;)</source>
        <translation>plan 不接受位置参数（参见 &apos;evmc plan --help&apos;）</translation>
    </message>
    <message>
        <source>plan needs --out PLAN.json</source>
        <translation>plan 需要 --out PLAN.json</translation>
    </message>
    <message>
        <source>--cap &apos;%1&apos; is not a positive whole number</source>
        <translation>--cap &apos;%1&apos; 不是正整数</translation>
    </message>
    <message>
        <source>--spoc3 replaces --from and --to</source>
        <translation>--spoc3 取代 --from 和 --to</translation>
    </message>
    <message>
        <source>cannot read the SpOC-3 problem in %1</source>
        <translation>无法读取 %1 中的 SpOC-3 问题</translation>
    </message>
    <message>
        <source>--chromosome needs --spoc3</source>
        <translation>--chromosome 需要 --spoc3</translation>
    </message>
    <message>
        <source>plan needs --from A and --to B, or --spoc3 DIR</source>
        <translation>plan 需要 --from A 和 --to B，或 --spoc3 DIR</translation>
    </message>
    <message>
        <source>processor time: %1 ms per frame (all threads)</source>
        <translation>处理器时间：每帧 %1 ms（所有线程）</translation>
    </message>
    <message>
        <source>--plot %1: the file must end in .png or .pdf</source>
        <translation>--plot %1：文件必须以 .png 或 .pdf 结尾</translation>
    </message>
    <message>
        <source>step %1 (cube %2): %3</source>
        <translation>第 %1 步（立方体 %2）：%3</translation>
    </message>
    <message>
        <source>Air table: linear air drag per cube, N s/m (default 0)</source>
        <translation>气浮台：每个立方体的线性空气阻力，N s/m（默认 0）</translation>
    </message>
    <message>
        <source>--air-drag &apos;%1&apos; is not a drag coefficient from 0 to 10 N s/m</source>
        <translation>--air-drag &apos;%1&apos; 不是 0 到 10 N s/m 之间的阻力系数</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: %1</source>
        <translation>论文的质点模型：%1</translation>
    </message>
    <message>
        <source>paper&apos;s point-mass model: arrives at %1 s</source>
        <translation>论文的质点模型：在 %1 s 时到达</translation>
    </message>
    <message>
        <source>%1 has no maneuvers to simulate (a shape, not a script)</source>
        <translation>%1 中没有可仿真的机动（是形状，而非脚本）</translation>
    </message>
    <message>
        <source>--time &apos;%1&apos; is not a number of seconds between 0 and 86400</source>
        <translation>--time &apos;%1&apos; 不是 0 到 86400 之间的秒数</translation>
    </message>
    <message>
        <source>block (default, a solid block), plate (one layer) or tree (random, every cube seen).</source>
        <translation>block（默认，实心块）、plate（单层）或 tree（随机，每个立方体都可见）。</translation>
    </message>
    <message>
        <source>Usage: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</source>
        <translation>用法：evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]</translation>
    </message>
    <message>
        <source>Times the renderer on N cubes, one of them turning as in an animation, and prints milliseconds per frame (needs a display, e.g. xvfb-run).</source>
        <translation>用 N 个立方体（其中一个像动画中那样转动）计时渲染器，并输出每帧毫秒数（需要显示器，例如 xvfb-run）。</translation>
    </message>
    <message>
        <source>--shape &apos;%1&apos; is none of block, plate, tree</source>
        <translation>--shape &apos;%1&apos; 不是 block、plate、tree 之一</translation>
    </message>
    <message>
        <source>%1 cubes (%2, %3 drawn), %4, %5 frames at %6x%7 on %8: %9 ms per frame (%10 frames per second)</source>
        <translation>%1 个立方体（%2，绘制 %3 个），%4，%6x%7 下 %5 帧，在 %8 上：每帧 %9 毫秒（每秒 %10 帧）</translation>
    </message>
    <message>
        <source>%1 triangles in %2 draw calls per frame</source>
        <translation>每帧 %2 次绘制调用共 %1 个三角形</translation>
    </message>
    <message>
        <source>%1: the gap %2 mm is out of range (above 0, up to %3 mm)</source>
        <translation>%1：间隙 %2 mm 超出范围（大于 0，最大 %3 mm）</translation>
    </message>
    <message>
        <source>%1: the current %2 A is out of range (-%3 to %3 A)</source>
        <translation>%1：电流 %2 A 超出范围（-%3 到 %3 A）</translation>
    </message>
    <message>
        <source>the computation gave a value that is not a finite number; nothing was written</source>
        <translation>计算得到了非有限数值；未写入任何内容</translation>
    </message>
    <message>
        <source>%1:%2:%3: coefficients: %4 is out of range (at most 1e9 either way)</source>
        <translation>%1:%2:%3：coefficients：%4 超出范围（绝对值最大 1e9）</translation>
    </message>
    <message>
        <source>%1: %2 coefficients; a fit has at most 7 (degree 6)</source>
        <translation>%1：%2 个系数；拟合最多有 7 个（6 次）</translation>
    </message>
    <message>
        <source>--mu &apos;%1&apos; is not a number above 0, up to 1e6</source>
        <translation>--mu &apos;%1&apos; 不是大于 0 且不超过 1e6 的数</translation>
    </message>
    <message>
        <source>Plan: %1; %2 maneuvers (%3 pivots, %4 traversals); %5 of %6 cubes on the target (%7 %); %8 s processor time, %9 s wall clock (%10)</source>
        <translation>规划：%1；%2 个动作（%3 次枢转，%4 次横移）；%6 个立方体中 %5 个在目标上（%7 %）；处理器时间 %8 秒，实际时间 %9 秒（%10）</translation>
    </message>
    <message>
        <source>Shortened from %1 maneuvers, the first complete plan</source>
        <translation>由第一个完整规划（%1 个动作）缩短而来</translation>
    </message>
    <message>
        <source>short: the commands and -1; full: padded with -1 to the evaluator&apos;s 2 x cap + 1 entries (default short)</source>
        <translation>short：命令加 -1；full：用 -1 补足到评估器的 2 x 上限 + 1 个条目（默认 short）</translation>
    </message>
    <message>
        <source>The whole budget in processor seconds, building the plan and shortening it (default 20; 240 with --spoc3)</source>
        <translation>总预算（处理器秒），包括构建和缩短规划（默认 20；使用 --spoc3 时为 240）</translation>
    </message>
    <message>
        <source>Seed of the planner&apos;s random choices (default 1); attempts still stop on processor time, so plans can differ a little between runs</source>
        <translation>规划器随机选择的种子（默认 1）；尝试仍按处理器时间停止，因此各次运行的规划可能略有不同</translation>
    </message>
    <message>
        <source>--seed &apos;%1&apos; is not a positive whole number</source>
        <translation>--seed &apos;%1&apos; 不是正整数</translation>
    </message>
    <message>
        <source>--chromosome-format &apos;%1&apos; is not short or full</source>
        <translation>--chromosome-format &apos;%1&apos; 既不是 short 也不是 full</translation>
    </message>
    <message>
        <source>--chromosome-format needs --chromosome</source>
        <translation>--chromosome-format 需要 --chromosome</translation>
    </message>
    <message>
        <source>the command cap of SpOC-3 problem &apos;%1&apos; is not known (no problem.json): give --cap N</source>
        <translation>SpOC-3 问题 &apos;%1&apos; 的命令上限未知（没有 problem.json）：请给出 --cap N</translation>
    </message>
    <message>
        <source>--from %1, --to %2</source>
        <translation>--from %1，--to %2</translation>
    </message>
    <message>
        <source>SpOC-3 %1: %2 of %3 commands, %4 of %5 cubes placed; %6 score %7, fitness %8</source>
        <translation>SpOC-3 %1：%3 条命令中用了 %2 条，%5 个立方体中放置了 %4 个；%6 得分 %7，适应度 %8</translation>
    </message>
    <message>
        <source>official</source>
        <translation>官方</translation>
    </message>
    <message>
        <source>unofficial (no problem.json)</source>
        <translation>非官方（没有 problem.json）</translation>
    </message>
    <message>
        <source>cannot draw the image %1</source>
        <translation>无法绘制图像 %1</translation>
    </message>
    <message>
        <source>The paper&apos;s cases on schedules of the paper&apos;s lengths (the paper&apos;s numbers: 1.53 s, 1.03 s, 1.13 s are its programmed schedules, not measured swings; the split into launch, travel and catch is core&apos;s default proportions, not the paper&apos;s). What the physics says of them:</source>
        <translation>按论文时长的时间表运行论文的案例（论文数值：1.53 s、1.03 s、1.13 s 是其编程时间表的长度，不是测得的摆动时间；发射、行进、捕获的划分采用 core 的默认比例，而非论文的）。物理模型的结果：</translation>
    </message>
    <message>
        <source>core: the paper&apos;s mu = 874 at every current</source>
        <translation>磁芯：论文的 mu = 874（所有电流下恒定）</translation>
    </message>
    <message>
        <source>core: physical model (demagnetized, saturating rod; nothing fitted)</source>
        <translation>磁芯：物理模型（退磁、饱和的磁棒；无拟合）</translation>
    </message>
    <message>
        <source>swing: launch to the faces meeting; caught: launch to the catch bond; spare: schedule left after the catch; min launch / min travel: shortest phase that still catches (bisection, 1 ms), the others as scheduled.</source>
        <translation>摆动：从发射到两面相接；捕获：从发射到捕获连接；余量：捕获后剩余的时间表；最短发射／最短行进：仍能捕获的最短阶段（二分法，1 ms），其余按时间表。</translation>
    </message>
    <message>
        <source>%1 of %2 cases caught on the paper&apos;s schedules.</source>
        <translation>按论文的时间表，%2 个案例中捕获 %1 个。</translation>
    </message>
    <message>
        <source>Launching pulse, s (default: the script&apos;s launch phase)</source>
        <translation>发射脉冲，s（默认：脚本的发射阶段）</translation>
    </message>
    <message>
        <source>Integration step, s (default 0.0002)</source>
        <translation>积分步长，s（默认 0.0002）</translation>
    </message>
    <message>
        <source>Force law: mu (the paper&apos;s mu = 874 at every current, default) or physical (saturating core)</source>
        <translation>力定律：mu（论文的 mu = 874，所有电流下恒定，默认）或 physical（饱和磁芯）</translation>
    </message>
    <message>
        <source>--dt &apos;%1&apos; is not a step from 0.000001 to 0.005 s</source>
        <translation>--dt &apos;%1&apos; 不是 0.000001 到 0.005 s 之间的步长</translation>
    </message>
    <message>
        <source>--core &apos;%1&apos; is not mu or physical</source>
        <translation>--core &apos;%1&apos; 既不是 mu 也不是 physical</translation>
    </message>
    <message>
        <source>%1 has %2 cubes; simulate handles at most %3</source>
        <translation>%1 有 %2 个立方体；simulate 最多处理 %3 个</translation>
    </message>
    <message>
        <source>Streams a script&apos;s timed magnet commands to the EVMC transmitter over a serial port (or a pseudo-terminal such as evmc-txemu&apos;s). It waits for the transmitter to answer (a Nano resets when its port opens), uploads the schedule as the transmitter&apos;s queue allows, arms it and, with --trigger, starts it; otherwise the transmitter&apos;s button starts it. Ctrl-C aborts: every magnet off. When the link fails (no answer, damaged or lost bytes) it writes ABORT before closing the port. Exit code 0 when the schedule ran to its end, 3 when the link failed or the run was stopped (aborted, the transmitter&apos;s radio failed, or the transmitter stopped hearing the host).</source>
        <translation>通过串口（或 evmc-txemu 之类的伪终端）将脚本的定时磁铁命令发送到 EVMC 发射器。它等待发射器应答（Nano 在端口打开时会复位），按发射器队列允许的速度上传计划，将其置于待命状态，并在使用 --trigger 时启动；否则由发射器的按钮启动。Ctrl-C 中止：所有磁铁关闭。链路失败时（无应答、字节损坏或丢失），会在关闭端口前写入 ABORT。计划运行到结束时退出码为 0，链路失败或运行被停止（被中止、发射器无线故障或发射器收不到主机）时为 3。</translation>
    </message>
    <message>
        <source>wrote ABORT %1 times before closing the port (unconfirmed; without the host the transmitter stops a run by itself after 1 s)</source>
        <translation>关闭端口前已写入 ABORT %1 次（未确认；没有主机时，发射器会在 1 秒后自行停止运行）</translation>
    </message>
    <message>
        <source>Link: %1 frames sent, %2 sent again (%3 reported damaged by the transmitter, %4 unanswered), %5 acks, %6 naks, %7 damaged answers received, last round trip %8 ms.</source>
        <translation>链路：已发送 %1 帧，重发 %2 帧（发射器报告损坏 %3，无应答 %4），%5 个 ACK，%6 个 NAK，收到 %7 个损坏的应答，最近往返时间 %8 ms。</translation>
    </message>
    <message>
        <source>cannot draw the plot &apos;%1&apos;</source>
        <translation>无法绘制图表 &apos;%1&apos;</translation>
    </message>
    <message>
        <source>current_A  mu(per-current LSQ)  mu(I) fit  physical core (equivalent mu at %1 mm)</source>
        <translation>current_A  mu(逐电流最小二乘)  mu(I) 拟合  物理磁芯 (%1 mm 处的等效 mu)</translation>
    </message>
    <message>
        <source>Writes SYNTHETIC force measurements (not measured: the paper publishes none) for trying &apos;forces calibrate&apos;: the paper&apos;s two experiments, 5 trials each, from the saturating physical core model, with Gaussian noise.</source>
        <translation>写出合成的力测量数据 (并非测量值: 论文未公布任何数据), 用于试用 &apos;forces calibrate&apos;: 论文的两个实验, 各 5 次, 来自会饱和的物理磁芯模型, 带高斯噪声。</translation>
    </message>
    <message>
        <source>Force law: the calibrated mu(I) of a fit.json written by &apos;evmc forces calibrate&apos; (instead of --core)</source>
        <translation>力定律: 由 &apos;evmc forces calibrate&apos; 写出的 fit.json 中校准的 mu(I) (代替 --core)</translation>
    </message>
    <message>
        <source>give --core or --fit, not both</source>
        <translation>请给出 --core 或 --fit, 不要同时给出</translation>
    </message>
    <message>
        <source>Lower bound: not computed (more than %1 cubes of one type to match)</source>
        <translation>下界：未计算（同一类型需匹配的立方体超过 %1 个）</translation>
    </message>
    <message>
        <source>Lower bound: %1 maneuvers (each cube matched to a target cell, at least max(Linf, ceil(L1/2)) maneuvers each); the plan has %2 times that</source>
        <translation>下界：%1 次操作（每个立方体匹配到一个目标单元，每个至少 max(Linf, ceil(L1/2)) 次操作）；计划是其 %2 倍</translation>
    </message>
    <message>
        <source>Also report how many maneuvers could run in parallel, and a lower bound on the maneuvers</source>
        <translation>同时报告可并行执行的操作数量，以及操作数的下界</translation>
    </message>
    <message>
        <source>Electromagnet forces: sweep, calibrate, convergence, phase-sweep, table, synthesize</source>
        <translation>电磁铁力：sweep、calibrate、convergence、phase-sweep、table、synthesize</translation>
    </message>
    <message>
        <source>the paper&apos;s Ampere sum against where the second helix starts (0 to 360 degrees)</source>
        <translation>论文的安培求和随第二个螺旋起点（0 到 360 度）的变化</translation>
    </message>
    <message>
        <source>The paper&apos;s discretized Ampere sum at one gap as the start of coil 2&apos;s helix turns about its axis from 0 to 360 degrees, against the loop method (the converged reference, which does not depend on it). Both coils at --current, like polarities; force_N is along the line from coil 1 to coil 2: positive repels.</source>
        <translation>在一个间隙下，线圈 2 的螺旋起点绕其轴从 0 转到 360 度时论文的离散安培求和，与环路法（收敛的参考值，与起点无关）对比。两个线圈均为 --current，同极性；force_N 沿线圈 1 到线圈 2 的连线：正值为排斥。</translation>
    </message>
    <message>
        <source>Gap in mm (default 0.5)</source>
        <translation>间隙，单位 mm（默认 0.5）</translation>
    </message>
    <message>
        <source>Ampere elements per turn (default 10, the paper&apos;s)</source>
        <translation>每匝安培元数（默认 10，论文的值）</translation>
    </message>
    <message>
        <source>Steps from 0 to 360 degrees (default 36: every 10 degrees)</source>
        <translation>从 0 到 360 度的步数（默认 36：每 10 度）</translation>
    </message>
    <message>
        <source>Plot of force against the helix phase (.png or .pdf)</source>
        <translation>力随螺旋相位变化的曲线图（.png 或 .pdf）</translation>
    </message>
    <message>
        <source>--core physical has no Ampere sum (it always uses the loop method); give mu or air</source>
        <translation>--core physical 没有安培求和（它总是使用环路法）；请指定 mu 或 air</translation>
    </message>
    <message>
        <source>--gap &apos;%1&apos; is not a number of millimetres</source>
        <translation>--gap &apos;%1&apos; 不是毫米数</translation>
    </message>
    <message>
        <source>--per-turn &apos;%1&apos; is not a whole number of 3 to %2 (at most 2 million elements per coil of %3 turns)</source>
        <translation>--per-turn &apos;%1&apos; 不是 3 到 %2 的整数（%3 匝的线圈每个最多 200 万个元）</translation>
    </message>
    <message>
        <source>--steps &apos;%1&apos; is not a whole number of 2 to 3600</source>
        <translation>--steps &apos;%1&apos; 不是 2 到 3600 的整数</translation>
    </message>
    <message>
        <source>the loop method&apos;s force is 0 at these settings: no percentage to give</source>
        <translation>在这些设置下环路法的力为 0：无法给出百分比</translation>
    </message>
    <message>
        <source>%1 per turn (the paper&apos;s)</source>
        <translation>每匝 %1 个（论文的值）</translation>
    </message>
    <message>
        <source>%1 per turn</source>
        <translation>每匝 %1 个</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum, %1 (%2 elements per coil); %3, gap %4 mm, %5 A, core %6</source>
        <translation>论文的安培求和，%1（每个线圈 %2 个元）；%3，间隙 %4 mm，%5 A，磁芯 %6</translation>
    </message>
    <message>
        <source>Loop method (the converged reference): %1 N</source>
        <translation>环路法（收敛的参考值）：%1 N</translation>
    </message>
    <message>
        <source>phase_deg    ampere_N   % of loops</source>
        <translation>phase_deg    ampere_N   占 loops 的 %</translation>
    </message>
    <message>
        <source>%1 % (at %2 degrees) to %3 % (at %4 degrees) of the loop method&apos;s force</source>
        <translation>环路法力的 %1 %（%2 度处）到 %3 %（%4 度处）</translation>
    </message>
    <message>
        <source>Over %1 phases: %2; mean %3 %</source>
        <translation>在 %1 个相位上：%2；平均 %3 %</translation>
    </message>
    <message>
        <source>%1 Ampere sums in %2 s</source>
        <translation>%1 次安培求和，用时 %2 s</translation>
    </message>
    <message>
        <source>The paper&apos;s Ampere sum against where coil 2&apos;s helix starts (%1, gap %2 mm, %3 A, core %4)</source>
        <translation>论文的安培求和随线圈 2 螺旋起点的变化（%1，间隙 %2 mm，%3 A，磁芯 %4）</translation>
    </message>
    <message>
        <source>start of coil 2&apos;s helix (degrees)</source>
        <translation>线圈 2 螺旋起点（度）</translation>
    </message>
    <message>
        <source>Ampere sum, %1: %2 % to %3 %</source>
        <translation>安培求和，%1：%2 % 到 %3 %</translation>
    </message>
    <message>
        <source>loop method (converged reference, 100 %)</source>
        <translation>环路法（收敛的参考值，100 %）</translation>
    </message>
    <message>
        <source>core: the calibrated mu(I) of %1</source>
        <translation>磁芯：%1 的校准 mu(I)</translation>
    </message>
    <message>
        <source>Simulate the paper&apos;s cases on its schedules: swing, catch, time to spare, shortest phases (the paper&apos;s mu and the physical core; with --fit also the calibrated mu(I))</source>
        <translation>按论文的时间表模拟论文的案例：摆动、捕获、剩余时间、最短阶段（论文的 mu 与物理磁芯；加 --fit 时还有校准的 mu(I)）</translation>
    </message>
    <message>
        <source>--current-scale %1 drives the magnets at %2 A; %3 is known up to %4 A only (beyond it the force would grow with I^2, as a saturating core does not)</source>
        <translation>--current-scale %1 使磁铁电流为 %2 A；%3 只到 %4 A 为止已知（超过后力将按 I^2 增长，而饱和磁芯并非如此）</translation>
    </message>
    <message>
        <source>the calibrated mu(I)</source>
        <translation>校准的 mu(I)</translation>
    </message>
    <message>
        <source>the physical core</source>
        <translation>物理磁芯</translation>
    </message>
    <message>
        <source>case</source>
        <translation>案例</translation>
    </message>
    <message>
        <source>schedule s</source>
        <translation>时间表 s</translation>
    </message>
    <message>
        <source>swing s</source>
        <translation>摆动 s</translation>
    </message>
    <message>
        <source>caught s</source>
        <translation>捕获 s</translation>
    </message>
    <message>
        <source>spare s</source>
        <translation>余量 s</translation>
    </message>
    <message>
        <source>peak deg/s</source>
        <translation>峰值 deg/s</translation>
    </message>
    <message>
        <source>impact deg/s</source>
        <translation>撞击 deg/s</translation>
    </message>
    <message>
        <source>impact mm/s</source>
        <translation>撞击 mm/s</translation>
    </message>
    <message>
        <source>min launch s</source>
        <translation>最短发射 s</translation>
    </message>
    <message>
        <source>min travel s</source>
        <translation>最短行进 s</translation>
    </message>
    <message>
        <source>result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Of the difference: %1 maneuvers from which cube goes to which cell (the same bound from each cube&apos;s start to where the plan ends it: %2), %3 from the ways (the plan&apos;s maneuvers beyond that bound)</source>
        <translation>差值中：%1 次机动来自哪个立方体去哪个单元的选择（从每个立方体的起点到计划使其停止之处的同一下界：%2），%3 次来自路径（计划超出该下界的机动）</translation>
    </message>
</context>
<context>
    <name>evmc::app::link::Text</name>
    <message>
        <source>message slot %1 ms is outside %2..255 ms</source>
        <translation>消息时隙 %1 ms 超出 %2..255 ms</translation>
    </message>
    <message>
        <source>step %1 starts after slot 65535 (%2 s at %3 ms per slot): the schedule is too long</source>
        <translation>第 %1 步在时隙 65535 之后才开始（%2 s，每时隙 %3 ms）：时间表过长</translation>
    </message>
    <message>
        <source>step %1 of the script is illegal; only complete scripts are sent</source>
        <translation>脚本的第 %1 步非法；只发送完整的脚本</translation>
    </message>
    <message>
        <source>cube IDs above 511 cannot be addressed by the 16-bit command: %1</source>
        <translation>16 位指令无法寻址大于 511 的立方体 ID：%1</translation>
    </message>
    <message>
        <source>there is no step %1 (the script has %2)</source>
        <translation>没有第 %1 步（脚本共 %2 步）</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>%1: DTR cannot be set (%2); carrying on without it</source>
        <translation>%1：无法设置 DTR（%2）；将不使用 DTR 继续</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>the frame arrived damaged</source>
        <translation>收到的帧已损坏</translation>
    </message>
    <message>
        <source>unknown message type</source>
        <translation>未知的消息类型</translation>
    </message>
    <message>
        <source>malformed payload</source>
        <translation>格式错误的有效载荷</translation>
    </message>
    <message>
        <source>not allowed in the transmitter&apos;s present state</source>
        <translation>发射器当前状态下不允许</translation>
    </message>
    <message>
        <source>queue full</source>
        <translation>队列已满</translation>
    </message>
    <message>
        <source>reason %1</source>
        <translation>原因 %1</translation>
    </message>
    <message>
        <source>lost the port: %1</source>
        <translation>端口丢失：%1</translation>
    </message>
    <message>
        <source>opened %1; waiting for the transmitter to answer</source>
        <translation>已打开 %1；正在等待发射器应答</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>已关闭 %1</translation>
    </message>
    <message>
        <source>the link was closed</source>
        <translation>链路已关闭</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>错误：%1</translation>
    </message>
    <message>
        <source>cannot write to %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source> (ahead of the queue)</source>
        <translation> （越过队列）</translation>
    </message>
    <message>
        <source>a schedule is already running</source>
        <translation>已有时间表正在运行</translation>
    </message>
    <message>
        <source>the transmitter is not connected</source>
        <translation>发射器未连接</translation>
    </message>
    <message>
        <source>the schedule has no commands</source>
        <translation>时间表中没有指令</translation>
    </message>
    <message>
        <source>damaged frame received (error %1), dropped</source>
        <translation>收到损坏的帧（错误 %1），已丢弃</translation>
    </message>
    <message>
        <source>transmitter answered after %1 ms</source>
        <translation>发射器在 %1 ms 后应答</translation>
    </message>
    <message>
        <source>aborted: every magnet switched off</source>
        <translation>已中止：所有磁铁已关闭</translation>
    </message>
    <message>
        <source>the transmitter refused %1: %2</source>
        <translation>发射器拒绝了 %1：%2</translation>
    </message>
    <message>
        <source>schedule completed: %1 commands in %2 slots</source>
        <translation>时间表已完成：%2 个时隙内 %1 条指令</translation>
    </message>
    <message>
        <source>%1 does not take data: %2 bytes waiting for %3 ms</source>
        <translation>%1 不接收数据：%2 字节已等待 %3 ms</translation>
    </message>
    <message>
        <source>no answer from the transmitter on %1 within %2 s</source>
        <translation>%1 上的发射器在 %2 s 内无应答</translation>
    </message>
    <message>
        <source>the transmitter does not answer (%1 sent %2 times, no reply)</source>
        <translation>发射器无应答（%1 已发送 %2 次，无回复）</translation>
    </message>
    <message>
        <source>%1 went away (unplugged, or its other end closed): %2</source>
        <translation>%1 已消失（被拔出，或其另一端已关闭）：%2</translation>
    </message>
    <message>
        <source>cannot open %1: permission denied. Add your user to the group &apos;%2&apos; (sudo usermod -aG %2 $USER), then log out and in again</source>
        <translation>无法打开 %1：权限被拒绝。请将您的用户加入组“%2”（sudo usermod -aG %2 $USER），然后注销并重新登录</translation>
    </message>
    <message>
        <source>cannot open %1: %2 (is it open in another program, such as a serial monitor?)</source>
        <translation>无法打开 %1：%2（是否已被其他程序（如串口监视器）打开？）</translation>
    </message>
    <message>
        <source>its radio does not confirm its sends (radio fault)</source>
        <translation>其无线模块未确认发送（无线故障）</translation>
    </message>
    <message>
        <source>ABORT seq %1 written %2 times before letting go of the port (not waiting for its answer)</source>
        <translation>释放端口前已写入 ABORT seq %1 共 %2 次（不等待其应答）</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: the transmitter got it damaged (try %3)</source>
        <translation>%1 seq %2 已重发：发射器收到的数据已损坏（第 %3 次）</translation>
    </message>
    <message>
        <source>%1 seq %2 sent again: no answer (try %3)</source>
        <translation>%1 seq %2 已重发：无应答（第 %3 次）</translation>
    </message>
    <message>
        <source>the line to the transmitter damages data: %1 was sent %2 times; the transmitter got %3 of the copies damaged, %4 damaged answers came back, and %5 copies had no answer at all (check the cable and the baud rate)</source>
        <translation>通往发射器的线路损坏了数据：%1 已发送 %2 次；发射器收到的副本中有 %3 份已损坏，返回了 %4 个损坏的应答，%5 份副本完全没有应答（请检查电缆和波特率）</translation>
    </message>
    <message>
        <source>the transmitter&apos;s radio failed (a send was not confirmed) at slot %1: the run was stopped, %2 of %3 commands not sent; the cubes switch off by their watchdog</source>
        <translation>发射器的无线模块在时隙 %1 失效（一次发送未被确认）：运行已停止，%3 条命令中有 %2 条未发送；立方体将由其看门狗关闭</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it was itself stalled for 1 s or more and could not hear the host; %2 of %3 commands not sent</source>
        <translation>发射器在时隙 %1 停止了运行：它自身停顿了 1 秒或更久，无法接收主机；%3 条命令中有 %2 条未发送</translation>
    </message>
    <message>
        <source>the transmitter stopped the run at slot %1: it stopped hearing the host; %2 of %3 commands not sent</source>
        <translation>发射器在时隙 %1 停止了运行：它收不到主机了；%3 条命令中有 %2 条未发送</translation>
    </message>
    <message>
        <source>the run was stopped at the transmitter (slot %1); %2 of %3 commands not sent</source>
        <translation>运行已在发射器处停止（时隙 %1）；%3 条命令中有 %2 条未发送</translation>
    </message>
</context>
<context>
    <name>evmc::core</name>
    <message>
        <source>not valid JSON: %1</source>
        <translation>不是有效的 JSON：%1</translation>
    </message>
    <message>
        <source>a project file holds a JSON object</source>
        <translation>项目文件应包含一个 JSON 对象</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;evmc-project&quot;</source>
        <translation>&quot;format&quot; 必须为 &quot;evmc-project&quot;</translation>
    </message>
    <message>
        <source>unsupported project version (this evmc reads version %1)</source>
        <translation>不支持的项目版本（此 evmc 读取版本 %1）</translation>
    </message>
    <message>
        <source>unknown field &quot;%1&quot; (expected one of: %2)</source>
        <translation>未知字段 &quot;%1&quot;（应为以下之一：%2）</translation>
    </message>
    <message>
        <source>missing the &quot;script&quot; object</source>
        <translation>缺少 &quot;script&quot; 对象</translation>
    </message>
    <message>
        <source>missing the &quot;configuration&quot; object</source>
        <translation>缺少 &quot;configuration&quot; 对象</translation>
    </message>
    <message>
        <source>next_step must be a whole number in 0..%1</source>
        <translation>next_step 必须是 0..%1 之间的整数</translation>
    </message>
    <message>
        <source>cannot open the file</source>
        <translation>无法打开文件</translation>
    </message>
    <message>
        <source>there is no cube %1</source>
        <translation>不存在立方体 %1</translation>
    </message>
    <message>
        <source>the named pivot cube %1 does not exist</source>
        <translation>指定的翻转立方体 %1 不存在</translation>
    </message>
    <message>
        <source>cube %1 is not a face neighbour of cube %2 in the plane perpendicular to %3</source>
        <translation>在垂直于 %3 的平面内，立方体 %1 与立方体 %2 不是面相邻</translation>
    </message>
    <message>
        <source>cube %1 has no face neighbour in the plane perpendicular to %2 to pivot on</source>
        <translation>在垂直于 %2 的平面内，立方体 %1 没有可作为翻转支点的面相邻立方体</translation>
    </message>
    <message>
        <source>the path of cube %1 about cube %2 is obstructed by %3</source>
        <translation>立方体 %1 绕立方体 %2 的路径被 %3 阻挡</translation>
    </message>
    <message>
        <source>moving cube %1 would split the structure: the other cubes would lose face contact</source>
        <translation>移动立方体 %1 会使结构断开：其他立方体将失去面接触</translation>
    </message>
    <message>
        <source>the start configuration has no cubes</source>
        <translation>起始构型中没有立方体</translation>
    </message>
    <message>
        <source>the start has %1 cubes but the target %2 cells</source>
        <translation>起始构型有 %1 个立方体，但目标有 %2 个单元</translation>
    </message>
    <message>
        <source>the start configuration is not face-connected</source>
        <translation>起始构型不是面相连的</translation>
    </message>
    <message>
        <source>the target lists cell %1 twice</source>
        <translation>目标中单元 %1 出现了两次</translation>
    </message>
    <message>
        <source>the target shape is not face-connected</source>
        <translation>目标形状不是面相连的</translation>
    </message>
    <message>
        <source>cube type %1: the start has %2 more cubes than the target has cells</source>
        <translation>立方体类型 %1：起始构型的立方体比目标单元多 %2 个</translation>
    </message>
    <message>
        <source>no legal way on was found with %1 of %2 cubes in place</source>
        <translation>在 %2 个立方体中有 %1 个就位时，找不到可继续的合法走法</translation>
    </message>
    <message>
        <source>the configuration has no cubes</source>
        <translation>构型中没有立方体</translation>
    </message>
    <message>
        <source>cube ID %1 is out of range (1..%2)</source>
        <translation>立方体 ID %1 超出范围（1..%2）</translation>
    </message>
    <message>
        <source>cell %1 of cube %2 is out of range (coordinates within +-%3)</source>
        <translation>立方体 %2 的单元 %1 超出范围（坐标须在 +-%3 以内）</translation>
    </message>
    <message>
        <source>duplicate cube ID %1 (first used at line %2)</source>
        <translation>立方体 ID %1 重复（首次使用于第 %2 行）</translation>
    </message>
    <message>
        <source>cube %1 is in cell %2, which cube %3 already occupies</source>
        <translation>立方体 %1 位于单元 %2，而该单元已被立方体 %3 占用</translation>
    </message>
    <message>
        <source>the shape is not face-connected: cubes %1 touch no face of the largest group (%2 cubes)</source>
        <translation>形状不是面相连的：立方体 %1 未与最大分组（%2 个立方体）的任何面相接</translation>
    </message>
    <message>
        <source>field &quot;%1&quot; is given twice</source>
        <translation>字段 &quot;%1&quot; 给出了两次</translation>
    </message>
    <message>
        <source>further errors not shown: %1</source>
        <translation>未显示的其他错误：%1</translation>
    </message>
    <message>
        <source>expected a %1, found a %2</source>
        <translation>应为 %1，实际为 %2</translation>
    </message>
    <message>
        <source>expected a whole number, found %1</source>
        <translation>应为整数，实际为 %1</translation>
    </message>
    <message>
        <source>%1 is out of range (%2..%3)</source>
        <translation>%1 超出范围（%2..%3）</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>应为数字，实际为 %1</translation>
    </message>
    <message>
        <source>unknown format &quot;%1&quot; (expected &quot;evmc-script&quot; or &quot;evmc-shape&quot;)</source>
        <translation>未知格式 &quot;%1&quot;（应为 &quot;evmc-script&quot; 或 &quot;evmc-shape&quot;）</translation>
    </message>
    <message>
        <source>missing field &quot;%1&quot;</source>
        <translation>缺少字段 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>format version %1 is newer than this program reads (%2)</source>
        <translation>格式版本 %1 比本程序可读取的版本（%2）更新</translation>
    </message>
    <message>
        <source>expected [x, y, z] with three whole numbers</source>
        <translation>应为由三个整数组成的 [x, y, z]</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a rotation of the cube (write the world directions of body X, Y and Z, e.g. &quot;+X+Y+Z&quot; or &quot;+Y-X+Z&quot;)</source>
        <translation>&quot;%1&quot; 不是立方体的旋转（请写出本体 X、Y、Z 在世界坐标系中的方向，例如 &quot;+X+Y+Z&quot; 或 &quot;+Y-X+Z&quot;）</translation>
    </message>
    <message>
        <source>a shape file holds no maneuvers (use &quot;format&quot;: &quot;evmc-script&quot;)</source>
        <translation>形状文件不包含机动（请使用 &quot;format&quot;: &quot;evmc-script&quot;）</translation>
    </message>
    <message>
        <source>there is no cube %1 in the configuration</source>
        <translation>构型中没有立方体 %1</translation>
    </message>
    <message>
        <source>axis &quot;%1&quot; is not X, Y or Z</source>
        <translation>轴 &quot;%1&quot; 不是 X、Y 或 Z</translation>
    </message>
    <message>
        <source>direction &quot;%1&quot; is not CW or CCW</source>
        <translation>方向 &quot;%1&quot; 既不是 CW 也不是 CCW</translation>
    </message>
    <message>
        <source>unknown CSV header &quot;%1&quot; (expected &quot;index,x,y,z,type&quot; or &quot;x,y,z[,r,g,b,alpha]&quot;)</source>
        <translation>未知的 CSV 表头 &quot;%1&quot;（应为 &quot;index,x,y,z,type&quot; 或 &quot;x,y,z[,r,g,b,alpha]&quot;）</translation>
    </message>
    <message>
        <source>expected 5 fields (index,x,y,z,type), found %1</source>
        <translation>应有 5 个字段（index,x,y,z,type），实际为 %1 个</translation>
    </message>
    <message>
        <source>expected 3, 6 or 7 fields (x,y,z[,r,g,b,alpha]), found %1</source>
        <translation>应有 3、6 或 7 个字段（x,y,z[,r,g,b,alpha]），实际为 %1 个</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number within +-%2</source>
        <translation>&quot;%1&quot; 不是 +-%2 以内的整数</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube index (0..%2)</source>
        <translation>&quot;%1&quot; 不是立方体索引（0..%2）</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a cube type (0..1000)</source>
        <translation>&quot;%1&quot; 不是立方体类型（0..1000）</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; 不是数字</translation>
    </message>
    <message>
        <source>cube %1 did not reach its destination: it turned at most %2 of %3 degrees</source>
        <translation>立方体 %1 未到达目的地：最多只转过了 %3 度中的 %2 度</translation>
    </message>
    <message>
        <source>cube %1 reached its destination but was not caught: it arrived at %2 deg/s and rebounded</source>
        <translation>立方体 %1 到达了目的地但未被捕获：它以 %2 °/s 到达并弹回</translation>
    </message>
    <message>
        <source>the hinge between cubes %1 and %2 opened: the magnets could not hold it</source>
        <translation>立方体 %1 与 %2 之间的铰链脱开：磁铁无法保持住</translation>
    </message>
    <message>
        <source>cube %1 collided with cube %2</source>
        <translation>立方体 %1 与立方体 %2 发生碰撞</translation>
    </message>
    <message>
        <source>no force model is available for the physics preview</source>
        <translation>没有可用于物理预览的力模型</translation>
    </message>
    <message>
        <source>step %1 does not exist: the script has %2 step(s)</source>
        <translation>第 %1 步不存在：脚本共有 %2 步</translation>
    </message>
    <message>
        <source>step %1 cannot run: step %2 is illegal (%3)</source>
        <translation>第 %1 步无法执行：第 %2 步非法（%3）</translation>
    </message>
    <message>
        <source>step %1: %2</source>
        <translation>第 %1 步：%2</translation>
    </message>
    <message>
        <source>step %1 is illegal: %2</source>
        <translation>第 %1 步非法：%2</translation>
    </message>
    <message>
        <source>coil %1 must be positive (got %2 mm)</source>
        <translation>线圈的 %1 必须为正（实际为 %2 mm）</translation>
    </message>
    <message>
        <source>coil turns must be a positive whole number (got %1)</source>
        <translation>线圈匝数必须为正整数（实际为 %1）</translation>
    </message>
    <message>
        <source>coil layers must be a positive whole number (got %1)</source>
        <translation>线圈层数必须为正整数（实际为 %1）</translation>
    </message>
    <message>
        <source>coil has more layers (%1) than turns (%2)</source>
        <translation>线圈层数（%1）多于匝数（%2）</translation>
    </message>
    <message>
        <source>wire gauge %1 AWG is outside 0..56</source>
        <translation>线规 %1 AWG 超出 0..56</translation>
    </message>
    <message>
        <source>wire outer diameter %1 mm is smaller than its copper diameter %2 mm</source>
        <translation>导线外径 %1 mm 小于其铜线径 %2 mm</translation>
    </message>
    <message>
        <source>coil current is not a number</source>
        <translation>线圈电流不是数字</translation>
    </message>
    <message>
        <source>core initial permeability must be at least 1 (got %1)</source>
        <translation>磁芯的初始磁导率必须至少为 1（实际为 %1）</translation>
    </message>
    <message>
        <source>core saturation flux density must be positive (got %1 T)</source>
        <translation>磁芯的饱和磁通密度必须为正（实际为 %1 T）</translation>
    </message>
    <message>
        <source>effective permeability must be positive (got %1)</source>
        <translation>有效磁导率必须为正（实际为 %1）</translation>
    </message>
    <message>
        <source>measured resistance and inductance cannot be negative</source>
        <translation>实测电阻和电感不能为负</translation>
    </message>
    <message>
        <source>%1 turns per layer at a pitch of %2 mm need %3 mm, more than the winding length %4 mm</source>
        <translation>以 %2 mm 节距每层绕 %1 匝需要 %3 mm，超过绕组长度 %4 mm</translation>
    </message>
    <message>
        <source>the pitch %1 mm is finer than the wire (%2 mm): %3 layer(s) model a winding that needs about %4</source>
        <translation>节距 %1 mm 小于导线线径（%2 mm）：%3 层模型所对应的绕组大约需要 %4</translation>
    </message>
    <message>
        <source>a coil file holds one JSON object</source>
        <translation>线圈文件应包含一个 JSON 对象</translation>
    </message>
    <message>
        <source>unknown key (see docs/forces.md for the coil file keys)</source>
        <translation>未知的键（线圈文件的键参见 docs/forces.md）</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>应为整数</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>应为数字</translation>
    </message>
    <message>
        <source>%1 elements are too few for a coil of %2 layer(s)</source>
        <translation>对于 %2 层的线圈，%1 个元太少</translation>
    </message>
    <message>
        <source>the loop filament needs a whole number (3 or more) of elements per turn: %1 elements for %2 turns</source>
        <translation>环路细丝需要每匝整数个（3 个或更多）元：%2 匝对应 %1 个元</translation>
    </message>
    <message>
        <source>unknown arrangement &apos;%1&apos;</source>
        <translation>未知的布置 &apos;%1&apos;</translation>
    </message>
    <message>
        <source>not an evmc force table (no &apos;# evmc force table 1&apos; line)</source>
        <translation>不是 evmc 力表（没有 &apos;# evmc force table 1&apos; 行）</translation>
    </message>
    <message>
        <source>expected the column line gap_m,current_A,fx_N,fy_N,fz_N</source>
        <translation>应有列名行 gap_m,current_A,fx_N,fy_N,fz_N</translation>
    </message>
    <message>
        <source>expected five numbers</source>
        <translation>应为五个数字</translation>
    </message>
    <message>
        <source>the rows do not form a grid of at least 2 gaps, gap-major with ascending currents</source>
        <translation>各行未构成至少含 2 个间隙、以间隙为主序且电流递增的网格</translation>
    </message>
    <message>
        <source>coil 1: %1</source>
        <translation>线圈 1：%1</translation>
    </message>
    <message>
        <source>coil 2: %1</source>
        <translation>线圈 2：%1</translation>
    </message>
    <message>
        <source>the gap between the coils must be positive (got %1 mm)</source>
        <translation>线圈之间的间隙必须为正（实际为 %1 mm）</translation>
    </message>
    <message>
        <source>coil %1&apos;s axis and reference must be perpendicular unit vectors</source>
        <translation>线圈 %1 的轴与参考方向必须是相互垂直的单位向量</translation>
    </message>
    <message>
        <source>the coils overlap: their windings interpenetrate by %1 mm</source>
        <translation>线圈重叠：绕组相互穿入 %1 mm</translation>
    </message>
    <message>
        <source>the header has no column &apos;%1&apos; (need current_A, gap_mm, force_N, trial)</source>
        <translation>表头中没有列 &apos;%1&apos;（需要 current_A, gap_mm, force_N, trial）</translation>
    </message>
    <message>
        <source>%1 fields where the header has %2</source>
        <translation>有 %1 个字段，而表头有 %2 个</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; 不是数字</translation>
    </message>
    <message>
        <source>a current cannot be negative here (got %1 A)</source>
        <translation>此处电流不能为负（实际为 %1 A）</translation>
    </message>
    <message>
        <source>the gap must be positive (got %1 mm)</source>
        <translation>间隙必须为正（实际为 %1 mm）</translation>
    </message>
    <message>
        <source>the trial must be a whole number (got %1)</source>
        <translation>试验编号必须为整数（实际为 %1）</translation>
    </message>
    <message>
        <source>the uncertainty must be a positive number of newtons, at most %2 (got &apos;%1&apos;)</source>
        <translation>不确定度必须是不超过 %2 的正牛顿数（得到 &apos;%1&apos;）</translation>
    </message>
    <message>
        <source>no header line (current_A, gap_mm, force_N, trial)</source>
        <translation>没有表头行（current_A, gap_mm, force_N, trial）</translation>
    </message>
    <message>
        <source>no measurement rows</source>
        <translation>没有测量行</translation>
    </message>
    <message>
        <source>the degree of mu(I) must be 0..6 (got %1)</source>
        <translation>mu(I) 的次数必须为 0..6（实际为 %1）</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>应为 true 或 false</translation>
    </message>
    <message>
        <source>Launch</source>
        <translation>发射</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>行进</translation>
    </message>
    <message>
        <source>Catch</source>
        <translation>捕获</translation>
    </message>
    <message>
        <source>caught</source>
        <translation>已捕获</translation>
    </message>
    <message>
        <source>did not reach</source>
        <translation>未到达</translation>
    </message>
    <message>
        <source>overshot</source>
        <translation>过冲</translation>
    </message>
    <message>
        <source>hinge opened</source>
        <translation>铰链脱开</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>碰撞</translation>
    </message>
    <message>
        <source>not simulated</source>
        <translation>未仿真</translation>
    </message>
    <message>
        <source>the planner ran out of memory</source>
        <translation>规划器内存不足</translation>
    </message>
    <message>
        <source>placing the target anywhere compares every cube with every target cell: %1 cubes are more than the %2 it takes (place the target yourself)</source>
        <translation>任意放置目标会把每个立方体与每个目标单元比较：%1 个立方体超过了可处理的 %2 个（请自行放置目标）</translation>
    </message>
    <message>
        <source>the start and the target span %1 x %2 x %3 cells, and the planner&apos;s grid over that box would have %4 cells, more than its limit of %5 (place the target nearer the start, or anywhere)</source>
        <translation>起点和目标跨越 %1 x %2 x %3 个单元，规划器在该长方体上的网格将有 %4 个单元，超过其上限 %5（请把目标放得离起点更近，或任意放置）</translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation>不是 JSON 对象：%1</translation>
    </message>
    <message>
        <source>expected a whole number of at least %1</source>
        <translation>应为不小于 %1 的整数</translation>
    </message>
    <message>
        <source>says %1 cubes, but initial.csv has %2</source>
        <translation>给出 %1 个立方体，但 initial.csv 中有 %2 个</translation>
    </message>
    <message>
        <source>says %1 cube types, but initial.csv has %2</source>
        <translation>给出 %1 种立方体类型，但 initial.csv 中有 %2 种</translation>
    </message>
    <message>
        <source>expected a number from 0 to below 1</source>
        <translation>应为大于等于 0 且小于 1 的数</translation>
    </message>
    <message>
        <source>cannot write the file: no space left on the device (the old file is unchanged)</source>
        <translation>无法写入文件：设备上没有剩余空间（旧文件保持不变）</translation>
    </message>
    <message>
        <source>cannot write the file: the file system is read-only</source>
        <translation>无法写入文件：文件系统为只读</translation>
    </message>
    <message>
        <source>cannot write the file: permission denied</source>
        <translation>无法写入文件：权限不足</translation>
    </message>
    <message>
        <source>cannot write the file: its folder does not exist</source>
        <translation>无法写入文件：其文件夹不存在</translation>
    </message>
    <message>
        <source>cannot write the file: it is a folder</source>
        <translation>无法写入文件：这是一个文件夹</translation>
    </message>
    <message>
        <source>cannot write the file: too large for the file system (the old file is unchanged)</source>
        <translation>无法写入文件：对文件系统而言过大（旧文件保持不变）</translation>
    </message>
    <message>
        <source>cannot write the file: %1 (the old file is unchanged)</source>
        <translation>无法写入文件：%1（旧文件保持不变）</translation>
    </message>
    <message>
        <source>a gap, current or force is out of range (gap above 0 up to %1 m, |current| up to %2 A, |force| up to %3 N)</source>
        <translation>间隙、电流或力超出范围（间隙大于 0 且不超过 %1 m，|电流| 不超过 %2 A，|力| 不超过 %3 N）</translation>
    </message>
    <message>
        <source>the axis_offset_m or direction line is out of range (an offset under 1 m, a unit direction)</source>
        <translation>axis_offset_m 或 direction 行超出范围（偏移小于 1 m，方向为单位向量）</translation>
    </message>
    <message>
        <source>the current %1 A is out of range (0 to %2 A)</source>
        <translation>电流 %1 A 超出范围（0 到 %2 A）</translation>
    </message>
    <message>
        <source>the gap %1 mm is out of range (above 0, up to %2 mm)</source>
        <translation>间隙 %1 mm 超出范围（大于 0，最大 %2 mm）</translation>
    </message>
    <message>
        <source>the force %1 N is out of range (at most %2 N either way)</source>
        <translation>力 %1 N 超出范围（任一方向最大 %2 N）</translation>
    </message>
    <message>
        <source>launch</source>
        <translation>发射</translation>
    </message>
    <message>
        <source>hinge</source>
        <translation>铰链</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <source>catch</source>
        <translation>捕获</translation>
    </message>
    <message>
        <source>the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB</source>
        <translation>文件大小为 %1 MiB；evmc 只读取不超过 %2 MiB 的脚本、形状和项目文件</translation>
    </message>
    <message>
        <source>the air table turns cubes about Z only; cube %1 turns about %2</source>
        <translation>气浮台只让立方体绕 Z 轴转动；立方体 %1 绕 %2 轴转动</translation>
    </message>
    <message>
        <source>the air table holds one layer of cubes; cube %1 is at z = %2, cube %3 at z = %4</source>
        <translation>气浮台只承载一层立方体；立方体 %1 位于 z = %2，立方体 %3 位于 z = %4</translation>
    </message>
    <message>
        <source>the 2-link pendulum model takes two cubes; this lattice has %1</source>
        <translation>双连杆摆模型需要两个立方体；此阵列有 %1 个</translation>
    </message>
    <message>
        <source>the point-mass pendulum is singular at %1 s (its links come into line); use rigid cubes</source>
        <translation>质点摆在 %1 s 处奇异（其连杆成一直线）；请使用刚体立方体</translation>
    </message>
    <message>
        <source>a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3</source>
        <translation>%1 次的 mu(I) 至少需要 %2 个不同的非零电流；数据中有 %3 个</translation>
    </message>
    <message>
        <source>air-table pivot</source>
        <translation>气浮台翻转</translation>
    </message>
    <message>
        <source>air-table traversal</source>
        <translation>气浮台平移</translation>
    </message>
    <message>
        <source>microgravity pivot</source>
        <translation>微重力翻转</translation>
    </message>
    <message>
        <source>microgravity</source>
        <translation>微重力</translation>
    </message>
    <message>
        <source>airtable</source>
        <translation>气浮台</translation>
    </message>
    <message>
        <source>gravity</source>
        <translation>重力</translation>
    </message>
    <message>
        <source>pivot</source>
        <translation>翻转</translation>
    </message>
    <message>
        <source>traversal</source>
        <translation>平移</translation>
    </message>
</context>
</TS>
