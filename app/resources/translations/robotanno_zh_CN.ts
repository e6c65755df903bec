<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>ArmFollower</name>
    <message>
        <source>Position: not read from the controller</source>
        <translation>位置：尚未从控制器读取</translation>
    </message>
    <message>
        <source>Position stale since {time}: the arm may have moved since</source>
        <translation>位置自 {time} 起未更新：机械臂可能已经移动</translation>
    </message>
    <message>
        <source>Position: live</source>
        <translation>位置：实时</translation>
    </message>
</context>
<context>
    <name>ArmSketch</name>
    <message>
        <source>Side view at the power-on pose (J3 −90°, J5 −90°), lengths in mm. Dashed: not to scale.</source>
        <translation>上电姿态（J3 −90°，J5 −90°）的侧视图，长度单位 mm。虚线：未按比例。</translation>
    </message>
</context>
<context>
    <name>ArmView</name>
    <message>
        <source>Front</source>
        <translation>正视</translation>
    </message>
    <message>
        <source>View the arm from the front (+X)</source>
        <translation>从正面（+X）观察机械臂</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>侧视</translation>
    </message>
    <message>
        <source>View the arm from its side (−Y)</source>
        <translation>从侧面（−Y）观察机械臂</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <source>View the arm from above</source>
        <translation>从上方观察机械臂</translation>
    </message>
    <message>
        <source>Iso</source>
        <translation>等轴</translation>
    </message>
    <message>
        <source>View the arm from the front, side and above</source>
        <translation>从正面、侧面和上方（等轴测）观察机械臂</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>适应</translation>
    </message>
    <message>
        <source>Bring the arm and the path into view</source>
        <translation>使机械臂和路径全部可见</translation>
    </message>
    <message>
        <source>3D view unavailable: OpenGL {problem}</source>
        <translation>3D 视图不可用：OpenGL {problem}</translation>
    </message>
    <message>
        <source>Use the software renderer from the next start</source>
        <translation>下次启动时使用软件渲染</translation>
    </message>
</context>
<context>
    <name>Autosave</name>
    <message>
        <source>Autosave failed ({error}): save your programs yourself.</source>
        <translation>自动保存失败（{error}）：请手动保存程序。</translation>
    </message>
</context>
<context>
    <name>BackupDialog</name>
    <message>
        <source>Back up the controller</source>
        <translation>备份控制器</translation>
    </message>
    <message>
        <source>Reads the parameter file, oq and T_0 … T_120 (about half a minute).</source>
        <translation>读取参数文件、oq 以及 T_0 … T_120（约半分钟）。</translation>
    </message>
    <message>
        <source>&amp;Back up</source>
        <translation>备份(&amp;B)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>Folder for backups</source>
        <translation>备份文件夹</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
    <message>
        <source>Reading the controller…</source>
        <translation>正在读取控制器…</translation>
    </message>
    <message>
        <source>Reading slot {done} of {total}…</source>
        <translation>正在读取第 {done} 个文件槽，共 {total} 个…</translation>
    </message>
    <message>
        <source>Backup written to {folder}: {count} slots holding a file, in {seconds:.0f} s.</source>
        <translation>备份已写入 {folder}：{count} 个有文件的槽，用时 {seconds:.0f} 秒。</translation>
    </message>
    <message>
        <source>The backup failed: {error}</source>
        <translation>备份失败：{error}</translation>
    </message>
</context>
<context>
    <name>ChangesTable</name>
    <message>
        <source>Key</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Risk</source>
        <translation>风险</translation>
    </message>
    <message>
        <source>A key the form does not know: kept as it is.</source>
        <translation>表单不认识的参数：原样保留。</translation>
    </message>
    <message>
        <source>(missing)</source>
        <translation>（缺失）</translation>
    </message>
</context>
<context>
    <name>CodeView</name>
    <message>
        <source>Toggle comment</source>
        <translation>切换注释</translation>
    </message>
    <message>
        <source>Go to line…</source>
        <translation>转到行…</translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation>放大</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>缩小</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>恢复缩放</translation>
    </message>
    <message>
        <source>Go to line</source>
        <translation>转到行</translation>
    </message>
    <message>
        <source>Line (1–%1):</source>
        <translation>行（1–%1）：</translation>
    </message>
</context>
<context>
    <name>CommissionDialog</name>
    <message>
        <source>Open the &amp;folder</source>
        <translation>打开文件夹(&amp;F)</translation>
    </message>
    <message>
        <source>Risky changes: tick each one to confirm that you mean it</source>
        <translation>有风险的修改：请逐项勾选，确认这是您的本意</translation>
    </message>
    <message>
        <source>&amp;Upload to the controller</source>
        <translation>上传到控制器(&amp;U)</translation>
    </message>
    <message>
        <source>Upload &amp;with these risky changes</source>
        <translation>连同这些有风险的修改一起上传(&amp;W)</translation>
    </message>
    <message>
        <source>&amp;Retry</source>
        <translation>重试(&amp;R)</translation>
    </message>
    <message>
        <source>Restore &amp;previous</source>
        <translation>恢复先前的文件(&amp;P)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
    <message>
        <source>The controller is running a program or homing: file mode would stop it. Stop it first (Idle).</source>
        <translation>控制器正在运行程序或回零：进入文件模式会中断它。请先停止（空闲）。</translation>
    </message>
    <message>
        <source>Errors in this file: {count} (marked on the form). Fix them before uploading; the first, on line {line}: {message}</source>
        <translation>此文件有 {count} 个错误（已在表单中标出）。请先改正再上传；第一个在第 {line} 行：{message}</translation>
    </message>
    <message>
        <source>Restore the previous parameter file</source>
        <translation>恢复先前的参数文件</translation>
    </message>
    <message>
        <source>Upload parameters to the controller</source>
        <translation>将参数上传到控制器</translation>
    </message>
    <message>
        <source>Not uploaded</source>
        <translation>未上传</translation>
    </message>
    <message>
        <source>Step 1 of 4: reading the controller&apos;s file</source>
        <translation>第 1 步（共 4 步）：读取控制器的文件</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file, to show what the restore changes…</source>
        <translation>正在读取控制器的参数文件，以显示恢复将改变什么…</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file, kept as a backup before anything is written…</source>
        <translation>正在读取控制器的参数文件，在写入任何内容之前保存为备份…</translation>
    </message>
    <message>
        <source>Restoring the backup of {created}: {folder}</source>
        <translation>恢复 {created} 的备份：{folder}</translation>
    </message>
    <message>
        <source>Backup kept: {folder}</source>
        <translation>备份已保存：{folder}</translation>
    </message>
    <message>
        <source>Controller now</source>
        <translation>控制器当前</translation>
    </message>
    <message>
        <source>Step 2 of 4: what changes on the controller</source>
        <translation>第 2 步（共 4 步）：控制器上将改变的内容</translation>
    </message>
    <message>
        <source>The controller already holds this file: there is nothing to upload.</source>
        <translation>控制器中已是此文件：无需上传。</translation>
    </message>
    <message>
        <source>No value differs; only comments, spacing or order do. Upload the file all the same?</source>
        <translation>没有值不同；只有注释、空格或顺序不同。仍然上传此文件吗？</translation>
    </message>
    <message>
        <source>Values that change: {count}; risky (marked, listed first): {risky}. Each risky change needs its own confirmation after Upload.</source>
        <translation>改变的值：{count} 个；有风险的（已标出，排在最前）：{risky} 个。点击上传后，每个有风险的修改都需要单独确认。</translation>
    </message>
    <message>
        <source>Values that change: {count}; none of them is risky.</source>
        <translation>改变的值：{count} 个；均无风险。</translation>
    </message>
    <message>
        <source>Step 3 of 4: confirm the risky changes</source>
        <translation>第 3 步（共 4 步）：确认有风险的修改</translation>
    </message>
    <message>
        <source>These changes can make the arm move in a way it did not before. Tick each one, then upload.</source>
        <translation>这些修改可能使机械臂以不同于以往的方式运动。请逐项勾选，然后上传。</translation>
    </message>
    <message>
        <source>Step 4 of 4: upload and read-back</source>
        <translation>第 4 步（共 4 步）：上传并回读</translation>
    </message>
    <message>
        <source>Uploading to INI, then reading it back to compare byte for byte…</source>
        <translation>正在上传到 INI，然后回读逐字节比较…</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file failed: {error}. Nothing was written.</source>
        <translation>读取控制器的参数文件失败：{error}。未写入任何内容。</translation>
    </message>
    <message>
        <source>Verified: the controller holds the previous file again ({length} bytes, read back identical).</source>
        <translation>已校验：控制器重新保存了先前的文件（{length} 字节，回读一致）。</translation>
    </message>
    <message>
        <source>Verified: the controller holds the new file ({length} bytes, read back identical).</source>
        <translation>已校验：控制器保存了新文件（{length} 字节，回读一致）。</translation>
    </message>
    <message>
        <source>Done: the robot model, the jog limits and the program checks use this file now</source>
        <translation>完成：机器人模型、点动限位和程序检查现在都使用此文件</translation>
    </message>
    <message>
        <source>What the controller holds now: the file it held before the restore.</source>
        <translation>控制器现在保存的是：恢复之前的文件。</translation>
    </message>
    <message>
        <source>What the controller holds now: the backup&apos;s file.</source>
        <translation>控制器现在保存的是：备份中的文件。</translation>
    </message>
    <message>
        <source>What the controller holds now: its previous parameter file, unchanged.</source>
        <translation>控制器现在保存的是：先前的参数文件，未改变。</translation>
    </message>
    <message>
        <source>What the controller holds now: the new parameter file.</source>
        <translation>控制器现在保存的是：新的参数文件。</translation>
    </message>
    <message>
        <source>What the controller holds now: neither file, another one. Restore the previous file before moving the arm.</source>
        <translation>控制器现在保存的是：既不是旧文件也不是新文件，而是另一个。移动机械臂之前请恢复先前的文件。</translation>
    </message>
    <message>
        <source>What the controller holds now: not known. Once it is connected, retry, or restore the previous file, before moving the arm.</source>
        <translation>控制器现在保存的内容：未知。连接恢复后，移动机械臂之前请重试或恢复先前的文件。</translation>
    </message>
    <message>
        <source>Backup of {created}</source>
        <translation>{created} 的备份</translation>
    </message>
</context>
<context>
    <name>CompareDialog</name>
    <message>
        <source>Compare parameter files</source>
        <translation>比较参数文件</translation>
    </message>
    <message>
        <source>No difference: “{left}” and “{right}” hold the same file.</source>
        <translation>没有差别：“{left}”和“{right}”是同一个文件。</translation>
    </message>
    <message>
        <source>No value differs between “{left}” and “{right}”; only comments, spacing or order do.</source>
        <translation>“{left}”和“{right}”之间没有值不同；只有注释、空格或顺序不同。</translation>
    </message>
    <message>
        <source>Changes from “{left}” to “{right}”: {count}; risky (marked, listed first): {risky}.</source>
        <translation>从“{left}”到“{right}”的修改：{count} 个；有风险的（已标出，排在最前）：{risky} 个。</translation>
    </message>
    <message>
        <source>Changes from “{left}” to “{right}”: {count}; none of them is risky.</source>
        <translation>从“{left}”到“{right}”的修改：{count} 个；均无风险。</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
</context>
<context>
    <name>ConnectBar</name>
    <message>
        <source>Character encoding on the wire (GBK for Chinese comments)</source>
        <translation>串口传输的字符编码（含中文注释时用 GBK）</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Look for serial ports again</source>
        <translation>重新查找串口</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
    <message>
        <source>Encoding:</source>
        <translation>编码：</translation>
    </message>
    <message>
        <source>Simulated controller</source>
        <translation>模拟控制器</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
</context>
<context>
    <name>ConnectionStatus</name>
    <message>
        <source>Disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>Not responding</source>
        <translation>无响应</translation>
    </message>
    <message>
        <source>Port lost</source>
        <translation>端口丢失</translation>
    </message>
    <message>
        <source>Mode: {mode}</source>
        <translation>模式：{mode}</translation>
    </message>
    <message>
        <source>Polls: {answered} answered, {missed} missed</source>
        <translation>查询：{answered} 次已应答，{missed} 次未应答</translation>
    </message>
</context>
<context>
    <name>ConsolePanel</name>
    <message>
        <source>{command} names no control byte: use one of {names}, or a value such as !0x05</source>
        <translation>{command} 不是控制字节：请用 {names} 之一，或写出数值，如 !0x05</translation>
    </message>
    <message>
        <source>Hide polls</source>
        <translation>隐藏轮询</translation>
    </message>
    <message>
        <source>Hide the mode queries (0x05) and position queries sent by polling, and their answers</source>
        <translation>隐藏轮询发送的模式查询（0x05）和位置查询，以及它们的应答</translation>
    </message>
    <message>
        <source>Hex</source>
        <translation>十六进制</translation>
    </message>
    <message>
        <source>Show the raw bytes in hexadecimal</source>
        <translation>以十六进制显示原始字节</translation>
    </message>
    <message>
        <source>Find</source>
        <translation>查找</translation>
    </message>
    <message>
        <source>Find previous (Shift+F3)</source>
        <translation>查找上一个（Shift+F3）</translation>
    </message>
    <message>
        <source>Find next (F3)</source>
        <translation>查找下一个（F3）</translation>
    </message>
    <message>
        <source>Line to send, e.g. P=VE; a control byte with !, e.g. !DEBUG, !0x05, !STOP</source>
        <translation>要发送的行，如 P=VE；控制字节前加 !，如 !DEBUG、!0x05、!STOP</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>Save console…</source>
        <translation>保存控制台…</translation>
    </message>
    <message>
        <source>Save the records shown to a text file</source>
        <translation>将显示的记录保存为文本文件</translation>
    </message>
    <message>
        <source>Clear console</source>
        <translation>清空控制台</translation>
    </message>
    <message>
        <source>Find in console</source>
        <translation>在控制台中查找</translation>
    </message>
    <message>
        <source>Find next</source>
        <translation>查找下一个</translation>
    </message>
    <message>
        <source>Find previous</source>
        <translation>查找上一个</translation>
    </message>
    <message>
        <source>The traffic log cannot be written: {error}</source>
        <translation>无法写入通信日志：{error}</translation>
    </message>
    <message>
        <source>{line} runs until stopped, and soft limits are off in the controller: use the jog panel</source>
        <translation>{line} 会一直运动到被停止，而控制器的软限位已关闭：请使用点动面板</translation>
    </message>
    <message>
        <source>Not sent: {line} moves the arm and was not confirmed</source>
        <translation>未发送：{line} 会使机械臂运动，且未得到确认</translation>
    </message>
    <message>
        <source>Not sent: {reason}</source>
        <translation>未发送：{reason}</translation>
    </message>
    <message>
        <source>Not sent: not connected</source>
        <translation>未发送：未连接</translation>
    </message>
    <message>
        <source>Save console</source>
        <translation>保存控制台</translation>
    </message>
    <message>
        <source>Text files (*.txt);;All files (*)</source>
        <translation>文本文件 (*.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Not saved: {error}</source>
        <translation>未保存：{error}</translation>
    </message>
    <message>
        <source>{count} records saved to {path}</source>
        <translation>已将 {count} 条记录保存到 {path}</translation>
    </message>
    <message>
        <source>Not found: {text}</source>
        <translation>未找到：{text}</translation>
    </message>
</context>
<context>
    <name>ControllerParameterReader</name>
    <message>
        <source>Parameters not read</source>
        <translation>未读取参数</translation>
    </message>
    <message>
        <source>No usable parameter file: {reason}</source>
        <translation>没有可用的参数文件：{reason}</translation>
    </message>
    <message>
        <source>Degrees, soft limits, kinematics and the emergency stop are computed from the parameter file. Retry, open this controller&apos;s Parameter.ini from disk, or go on with the vendor&apos;s example (not this controller&apos;s values).</source>
        <translation>角度、软限位、运动学和急停都依据参数文件计算。请重试，或从磁盘打开本控制器的 Parameter.ini，或继续使用厂家示例（不是本控制器的数值）。</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>重试</translation>
    </message>
    <message>
        <source>Open a file…</source>
        <translation>打开文件…</translation>
    </message>
    <message>
        <source>Use the vendor&apos;s example</source>
        <translation>使用厂家示例</translation>
    </message>
    <message>
        <source>Mend it in the parameter form</source>
        <translation>在参数表单中修改</translation>
    </message>
    <message>
        <source>Open a parameter file</source>
        <translation>打开参数文件</translation>
    </message>
    <message>
        <source>Parameter files (*.ini *.INI);;All files (*)</source>
        <translation>参数文件 (*.ini *.INI);;所有文件 (*)</translation>
    </message>
    <message>
        <source>{file}: {detail}</source>
        <translation>{file}：{detail}</translation>
    </message>
</context>
<context>
    <name>DevicePanel</name>
    <message>
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Run and homing</source>
        <translation>运行与回零</translation>
    </message>
    <message>
        <source>Servo on</source>
        <translation>伺服使能</translation>
    </message>
    <message>
        <source>Servo off</source>
        <translation>伺服断开</translation>
    </message>
    <message>
        <source>Release brake</source>
        <translation>松开抱闸</translation>
    </message>
    <message>
        <source>Engage brake</source>
        <translation>抱闸</translation>
    </message>
    <message>
        <source>Clear alarm</source>
        <translation>清除报警</translation>
    </message>
    <message>
        <source>Clear position…</source>
        <translation>位置清零…</translation>
    </message>
    <message>
        <source>Drives (debug mode)</source>
        <translation>驱动器（调试模式）</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <source>Not connected: choose a port and press Connect.</source>
        <translation>未连接：请选择端口并点击“连接”。</translation>
    </message>
    <message>
        <source>The controller does not answer: check the cable and the power, or wait for it.</source>
        <translation>控制器无应答：请检查串口线和电源，或稍候。</translation>
    </message>
    <message>
        <source>Waiting for the controller to report its mode.</source>
        <translation>正在等待控制器报告其模式。</translation>
    </message>
    <message>
        <source>A mode change or file transfer is under way: wait for it to finish.</source>
        <translation>正在切换模式或传输文件：请等待完成。</translation>
    </message>
    <message>
        <source>Resetting: the arm drives to zero, then idles by itself.</source>
        <translation>正在复位：机械臂回到零位后自动进入空闲模式。</translation>
    </message>
    <message>
        <source>The controller is in this mode.</source>
        <translation>控制器已处于此模式。</translation>
    </message>
    <message>
        <source>Only in debug mode: switch to Debug first.</source>
        <translation>仅在调试模式下可用：请先切换到调试模式。</translation>
    </message>
    <message>
        <source>Only while a program runs (run or homing mode).</source>
        <translation>仅在程序运行时可用（运行或回零模式）。</translation>
    </message>
    <message>
        <source>Switch to {mode} mode (0x{byte}); the controller is stopped first where needed.</source>
        <translation>切换到{mode}模式（0x{byte}）；需要时先停止控制器。</translation>
    </message>
    <message>
        <source>Pause the program (0x30)</source>
        <translation>暂停程序（0x30）</translation>
    </message>
    <message>
        <source>Continue the program</source>
        <translation>继续运行程序</translation>
    </message>
    <message>
        <source>Enable the servo drives (SVON=1)</source>
        <translation>伺服使能（SVON=1）</translation>
    </message>
    <message>
        <source>Disable the servo drives (SVON=0)</source>
        <translation>伺服不使能（SVON=0）</translation>
    </message>
    <message>
        <source>Release the motor brakes (SVBM=1)</source>
        <translation>伺服不抱闸（SVBM=1）</translation>
    </message>
    <message>
        <source>Engage the motor brakes (SVBM=0)</source>
        <translation>伺服抱闸（SVBM=0）</translation>
    </message>
    <message>
        <source>Clear the drives&apos; alarms (CLR=SV_ALM)</source>
        <translation>清除驱动器报警（CLR=SV_ALM）</translation>
    </message>
    <message>
        <source>Set the position counters to zero (CLR=ST_PUL)</source>
        <translation>控制卡位置清零（CLR=ST_PUL）</translation>
    </message>
    <message>
        <source>Sends the stop of the current mode (0 in debug, 0x30 in run and homing, both where the mode is unknown), then idle (0x10), then soft reset (0x18), enabled in the parameter file</source>
        <translation>发送当前模式的停止（调试模式为 0，运行和回零模式为 0x30，模式未知时两者都发），然后空闲（0x10），再发软复位（0x18，参数文件中已启用）</translation>
    </message>
    <message>
        <source>Sends the stop of the current mode (0 in debug, 0x30 in run and homing, both where the mode is unknown), then idle (0x10); soft reset (0x18) is off in the parameter file</source>
        <translation>发送当前模式的停止（调试模式为 0，运行和回零模式为 0x30，模式未知时两者都发），然后空闲（0x10）；参数文件中软复位（0x18）已关闭</translation>
    </message>
    <message>
        <source>{how}. Key: Esc</source>
        <translation>{how}。按键：Esc</translation>
    </message>
    <message>
        <source>Emergency stop: not connected, nothing was sent.</source>
        <translation>急停：未连接，未发送任何内容。</translation>
    </message>
    <message>
        <source>0x30 (pause)</source>
        <translation>0x30（暂停）</translation>
    </message>
    <message>
        <source>0 (stop)</source>
        <translation>0（停止）</translation>
    </message>
    <message>
        <source>0x10 (idle)</source>
        <translation>0x10（空闲）</translation>
    </message>
    <message>
        <source>0x18 (soft reset)</source>
        <translation>0x18（软复位）</translation>
    </message>
    <message>
        <source>Emergency stop sent: {parts}.</source>
        <translation>已发送急停：{parts}。</translation>
    </message>
    <message>
        <source>Clear position</source>
        <translation>位置清零</translation>
    </message>
    <message>
        <source>Set all position counters to zero where the arm stands now? The controller then takes this pose as its zero position; homing and programs depend on it.</source>
        <translation>将机械臂当前位置的所有位置计数清零？控制器将以此姿态为零位，回零和程序都依赖于它。</translation>
    </message>
</context>
<context>
    <name>DiffView</name>
    <message>
        <source>No difference: {old} and {new} are the same.</source>
        <translation>没有差异：{old} 与 {new} 相同。</translation>
    </message>
    <message>
        <source>{count} lines differ between {old} and {new}.</source>
        <translation>{old} 与 {new} 之间有 {count} 行不同。</translation>
    </message>
</context>
<context>
    <name>DocumentTabs</name>
    <message>
        <source>The encoding the program is saved in</source>
        <translation>程序保存时使用的编码</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>Untitled {n}</source>
        <translation>未命名 {n}</translation>
    </message>
    <message>
        <source>Open program</source>
        <translation>打开程序</translation>
    </message>
    <message>
        <source>The file {path} does not exist (any more).</source>
        <translation>文件 {path} 不存在（已被移走或删除）。</translation>
    </message>
    <message>
        <source>Cannot open {path}: {reason}</source>
        <translation>无法打开 {path}：{reason}</translation>
    </message>
    <message>
        <source>Save program as</source>
        <translation>程序另存为</translation>
    </message>
    <message>
        <source>Not saved to {path}: {reason}</source>
        <translation>未保存到 {path}：{reason}</translation>
    </message>
    <message>
        <source>{name} has unsaved changes. Save them?</source>
        <translation>{name} 有未保存的修改。是否保存？</translation>
    </message>
    <message>
        <source>These programs have unsaved changes. Save them?</source>
        <translation>以下程序有未保存的修改。是否保存？</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的修改</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Programs ({patterns})</source>
        <translation>程序 ({patterns})</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>Not saved yet</source>
        <translation>尚未保存</translation>
    </message>
    <message>
        <source>Encoding: {encoding}, line ends {line_end}</source>
        <translation>编码：{encoding}，行尾 {line_end}</translation>
    </message>
    <message>
        <source>Slot: {slot} ({name})</source>
        <translation>文件槽：{slot}（{name}）</translation>
    </message>
    <message>
        <source>Program file</source>
        <translation>程序文件</translation>
    </message>
</context>
<context>
    <name>FieldEditor</name>
    <message>
        <source>default {value}</source>
        <translation>默认 {value}</translation>
    </message>
    <message>
        <source>Risky change: {consequence}</source>
        <translation>有风险的修改：{consequence}</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>缺失</translation>
    </message>
    <message>
        <source>invalid: {value}</source>
        <translation>无效：{value}</translation>
    </message>
</context>
<context>
    <name>FindBar</name>
    <message>
        <source>Find</source>
        <translation>查找</translation>
    </message>
    <message>
        <source>Replace with</source>
        <translation>替换为</translation>
    </message>
    <message>
        <source>Previous match (Shift+F3)</source>
        <translation>上一个匹配（Shift+F3）</translation>
    </message>
    <message>
        <source>Next match (F3)</source>
        <translation>下一个匹配（F3）</translation>
    </message>
    <message>
        <source>Match case</source>
        <translation>区分大小写</translation>
    </message>
    <message>
        <source>Whole word</source>
        <translation>全字匹配</translation>
    </message>
    <message>
        <source>Regular expression (Python syntax)</source>
        <translation>正则表达式（Python 语法）</translation>
    </message>
    <message>
        <source>Close the find bar</source>
        <translation>关闭查找栏</translation>
    </message>
    <message>
        <source>Replace</source>
        <translation>替换</translation>
    </message>
    <message>
        <source>Replace all</source>
        <translation>全部替换</translation>
    </message>
    <message>
        <source>Find…</source>
        <translation>查找…</translation>
    </message>
    <message>
        <source>Replace…</source>
        <translation>替换…</translation>
    </message>
    <message>
        <source>Find next</source>
        <translation>查找下一个</translation>
    </message>
    <message>
        <source>Find previous</source>
        <translation>查找上一个</translation>
    </message>
    <message>
        <source>Invalid pattern: {error}</source>
        <translation>无效的查找模式：{error}</translation>
    </message>
    <message>
        <source>No matches</source>
        <translation>没有匹配</translation>
    </message>
    <message>
        <source>{total} matches</source>
        <translation>{total} 处匹配</translation>
    </message>
    <message>
        <source>{current} of {total}</source>
        <translation>第 {current} 处，共 {total} 处</translation>
    </message>
    <message>
        <source>Invalid replacement: {error}</source>
        <translation>无效的替换内容：{error}</translation>
    </message>
    <message>
        <source>{count} replaced</source>
        <translation>已替换 {count} 处</translation>
    </message>
</context>
<context>
    <name>JobMessages</name>
    <message>
        <source>{job} failed: {error}</source>
        <translation>{job} 失败：{error}</translation>
    </message>
    <message>
        <source>Internal error in {where}: {error}. The application goes on; the details are logged.</source>
        <translation>{where} 内部错误：{error}。程序继续运行；详细信息已写入日志。</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Reconnecting</source>
        <translation>重新连接</translation>
    </message>
    <message>
        <source>The mode change</source>
        <translation>模式切换</translation>
    </message>
    <message>
        <source>The upload</source>
        <translation>上传</translation>
    </message>
    <message>
        <source>The read-back</source>
        <translation>读取</translation>
    </message>
    <message>
        <source>The query</source>
        <translation>查询</translation>
    </message>
    <message>
        <source>Teaching</source>
        <translation>示教</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file</source>
        <translation>读取控制器参数文件</translation>
    </message>
    <message>
        <source>Asking the firmware version</source>
        <translation>查询固件版本</translation>
    </message>
    <message>
        <source>The backup</source>
        <translation>备份</translation>
    </message>
    <message>
        <source>The restore</source>
        <translation>恢复</translation>
    </message>
</context>
<context>
    <name>JogPad</name>
    <message>
        <source>Switch to debug mode</source>
        <translation>切换到调试模式</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步进</translation>
    </message>
    <message>
        <source>Each click moves one step of the chosen size</source>
        <translation>每点击一次移动一个所选步长</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>按住</translation>
    </message>
    <message>
        <source>The arm moves while the button (or key) is held and stops when it is released</source>
        <translation>按住按钮（或按键）时机械臂运动，松开即停止</translation>
    </message>
    <message>
        <source>{size:g} ° / mm</source>
        <translation>{size:g} ° / mm</translation>
    </message>
    <message>
        <source>Step size: degrees for joints and turns, millimetres for X Y Z</source>
        <translation>步长：关节和旋转为度，X Y Z 为毫米</translation>
    </message>
    <message>
        <source>Jog:</source>
        <translation>点动：</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>步长：</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>Cartesian</source>
        <translation>直角坐标</translation>
    </message>
    <message>
        <source>Keyboard jogging</source>
        <translation>键盘点动</translation>
    </message>
    <message>
        <source>Keyboard jogging (the keys shown on the buttons, while the pad has focus)</source>
        <translation>键盘点动（使用按钮上所示的按键，点动面板获得焦点时有效）</translation>
    </message>
    <message>
        <source>Stop all motion</source>
        <translation>停止所有运动</translation>
    </message>
    <message>
        <source>Sends 0: every axis stops</source>
        <translation>发送 0：所有轴停止</translation>
    </message>
    <message>
        <source>{name} ({key})</source>
        <translation>{name} ({key})</translation>
    </message>
    <message>
        <source>Swing J{joint} repeatedly between 0° and {end}° (asks first; Stop ends it)</source>
        <translation>J{joint} 在 0° 与 {end}° 之间往复摆动（先询问确认；按停止结束）</translation>
    </message>
    <message>
        <source>Hold: sends {line} on press and J{joint}0 on release</source>
        <translation>按住：按下时发送 {line}，松开时发送 J{joint}0</translation>
    </message>
    <message>
        <source>Hold: sends {line} on press and 0 (stop all motion) on release</source>
        <translation>按住：按下时发送 {line}，松开时发送 0（停止所有运动）</translation>
    </message>
    <message>
        <source>Step: moves J{joint} by the step size (a relative G00 move)</source>
        <translation>步进：J{joint} 移动一个步长（相对 G00 运动）</translation>
    </message>
    <message>
        <source>moves the tool centre point {sign}{step} mm along {axis}</source>
        <translation>工具中心点沿 {axis} 移动 {sign}{step} mm</translation>
    </message>
    <message>
        <source>changes the angle {axis} of the tool by {sign}{step}°</source>
        <translation>工具角度 {axis} 改变 {sign}{step}°</translation>
    </message>
    <message>
        <source>Step: {what} on a straight line (a G21 move to the target pose). The line is checked first, every millimetre or degree, and refused where it leaves the arm&apos;s reach, passes a joint limit or needs another posture of the arm</source>
        <translation>步进：{what}，走直线（G21 运动到目标位姿）。先按每毫米或每度检查整条直线，超出机械臂可达范围、越过关节限位或需要改变机械臂姿态时拒绝执行</translation>
    </message>
    <message>
        <source>Jogging works in debug mode only. Switch the controller to debug mode to jog.</source>
        <translation>点动仅在调试模式下可用。请将控制器切换到调试模式后再点动。</translation>
    </message>
    <message>
        <source>Not connected. Connect to a controller, then switch it to debug mode to jog.</source>
        <translation>未连接。请先连接控制器，再切换到调试模式进行点动。</translation>
    </message>
</context>
<context>
    <name>JogPanel</name>
    <message>
        <source>Swing J{joint}</source>
        <translation>J{joint} 往复摆动</translation>
    </message>
    <message>
        <source>J{joint} will swing between 0° and {end}° again and again until you press Stop. Is the arm&apos;s whole path clear?</source>
        <translation>J{joint} 将在 0° 与 {end}° 之间反复摆动，直到按下停止。机械臂的整个运动路径是否畅通无阻？</translation>
    </message>
    <message>
        <source>A swing is running: press Stop first.</source>
        <translation>往复摆动正在进行：请先按停止。</translation>
    </message>
    <message>
        <source>The arm&apos;s position is not known yet: wait for the position readout, then jog again.</source>
        <translation>尚不知道机械臂的位置：请等待位置显示后再点动。</translation>
    </message>
    <message>
        <source>{line} refused: the arm cannot move that way from here (out of reach or at a soft limit)</source>
        <translation>{line} 被拒绝：机械臂无法从当前位置向该方向运动（超出可达范围或已到软限位）</translation>
    </message>
    <message>
        <source>Jogging {line}…</source>
        <translation>正在点动 {line}…</translation>
    </message>
    <message>
        <source>{line} stopped.</source>
        <translation>{line} 已停止。</translation>
    </message>
    <message>
        <source>{line} stopped: a second jog key was pressed.</source>
        <translation>{line} 已停止：按下了第二个点动键。</translation>
    </message>
    <message>
        <source>{line} stopped: the jog pad lost the keyboard focus.</source>
        <translation>{line} 已停止：点动面板失去了键盘焦点。</translation>
    </message>
    <message>
        <source>{line} stopped: the window was deactivated.</source>
        <translation>{line} 已停止：窗口失去了激活状态。</translation>
    </message>
    <message>
        <source>{line} ended: disconnected.</source>
        <translation>{line} 已结束：连接已断开。</translation>
    </message>
    <message>
        <source>{line} stopped: held longer than {seconds:g} s.</source>
        <translation>{line} 已停止：按住时间超过 {seconds:g} 秒。</translation>
    </message>
    <message>
        <source>{line} stopped ahead of the soft limit.</source>
        <translation>{line} 已在软限位之前停止。</translation>
    </message>
    <message>
        <source>{line} stopped: the controller left debug mode.</source>
        <translation>{line} 已停止：控制器已退出调试模式。</translation>
    </message>
    <message>
        <source>{line} stopped: the jog pad was hidden.</source>
        <translation>{line} 已停止：点动面板被隐藏。</translation>
    </message>
    <message>
        <source>J{joint} {sign}{step} ° step sent.</source>
        <translation>已发送 J{joint} {sign}{step} ° 步进。</translation>
    </message>
    <message>
        <source>{line} {step} {unit} step sent (a straight G21 line).</source>
        <translation>已发送 {line} {step} {unit} 步进（G21 直线）。</translation>
    </message>
    <message>
        <source>{along} {unit} into the line, at X {x} Y {y} Z {z} mm</source>
        <translation>在直线的 {along} {unit} 处（X {x} Y {y} Z {z} mm）</translation>
    </message>
    <message>
        <source>{line} step refused: {where}, J{joint} would pass its positive limit {limit}°.</source>
        <translation>{line} 步进被拒绝：{where}，J{joint} 将超出正限位 {limit}°。</translation>
    </message>
    <message>
        <source>{line} step refused: {where}, J{joint} would pass its negative limit {limit}°.</source>
        <translation>{line} 步进被拒绝：{where}，J{joint} 将超出负限位 {limit}°。</translation>
    </message>
    <message>
        <source>{line} step refused: {where}, the straight line needs J{joint} to jump by {jump}° (another posture of the arm).</source>
        <translation>{line} 步进被拒绝：{where}，这条直线需要 J{joint} 突变 {jump}°（机械臂需改变姿态）。</translation>
    </message>
    <message>
        <source>{line} step refused: the straight line leaves the arm&apos;s reach {where}.</source>
        <translation>{line} 步进被拒绝：{where}超出机械臂可达范围。</translation>
    </message>
    <message>
        <source>J{joint} swinging: press Stop to end it.</source>
        <translation>J{joint} 正在往复摆动：按停止结束。</translation>
    </message>
    <message>
        <source>Controller: {text}</source>
        <translation>控制器：{text}</translation>
    </message>
</context>
<context>
    <name>LayoutSwitcher</name>
    <message>
        <source>&amp;Jog and teach</source>
        <translation>点动与示教(&amp;J)</translation>
    </message>
    <message>
        <source>&amp;Program</source>
        <translation>程序(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Monitor</source>
        <translation>监视(&amp;M)</translation>
    </message>
    <message>
        <source>Jog, the pose and teaching beside the program</source>
        <translation>点动、位姿和示教放在程序旁边</translation>
    </message>
    <message>
        <source>The program large, the device and the console beside it</source>
        <translation>程序放大，设备和控制台在旁边</translation>
    </message>
    <message>
        <source>The arm, its plots, the pose and the device, to watch a run</source>
        <translation>机械臂、曲线、位姿和设备，用于监视运行</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>恢复布局(&amp;R)</translation>
    </message>
    <message>
        <source>Put the panels of this layout back where they were at first</source>
        <translation>将此布局的各面板放回最初的位置</translation>
    </message>
</context>
<context>
    <name>LimitBar</name>
    <message>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <source>Soft limits {negative} … {positive}, power-on angle {power_on}</source>
        <translation>软件限位 {negative} … {positive}，上电角度 {power_on}</translation>
    </message>
    <message>
        <source>The negative limit must be below the positive limit.</source>
        <translation>负限位必须小于正限位。</translation>
    </message>
    <message>
        <source>The power-on angle lies outside the soft limits.</source>
        <translation>上电角度超出软件限位。</translation>
    </message>
</context>
<context>
    <name>LogFolderOpener</name>
    <message>
        <source>Open log folder</source>
        <translation>打开日志文件夹</translation>
    </message>
    <message>
        <source>Show the folder of the traffic log, to send it to support</source>
        <translation>打开通信日志所在的文件夹，以便发送给技术支持</translation>
    </message>
</context>
<context>
    <name>LostBanner</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Reconnect now</source>
        <translation>立即重连</translation>
    </message>
    <message>
        <source>Connection lost ({reason}). Every control that sends is disabled.</source>
        <translation>连接丢失（{reason}）。所有发送指令的控件已禁用。</translation>
    </message>
    <message>
        <source>Connection lost ({reason}). Reconnecting in {seconds} s…</source>
        <translation>连接丢失（{reason}）。{seconds} 秒后重新连接…</translation>
    </message>
    <message>
        <source>Connection lost ({reason}). Looking for the port…</source>
        <translation>连接丢失（{reason}）。正在查找端口…</translation>
    </message>
    <message>
        <source>Connection lost ({reason}). Not reconnecting: press Connect to try again.</source>
        <translation>连接丢失（{reason}）。不再自动重连：请点击“连接”重试。</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>RobotAnno Studio</source>
        <translation>RobotAnno Studio</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>安全</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>控制台</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>问题</translation>
    </message>
    <message>
        <source>Slots</source>
        <translation>文件槽</translation>
    </message>
    <message>
        <source>not known (not connected, or not answered)</source>
        <translation>未知（未连接或无应答）</translation>
    </message>
    <message>
        <source>RobotAnno Studio {version}
Kinematics: {backend}
Controller firmware: {firmware}</source>
        <translation>RobotAnno Studio {version}
运动学：{backend}
控制器固件：{firmware}</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>About RobotAnno Studio</source>
        <translation>关于 RobotAnno Studio</translation>
    </message>
    <message>
        <source>Servo: unknown</source>
        <translation>伺服：未知</translation>
    </message>
    <message>
        <source>Servo: on</source>
        <translation>伺服：使能</translation>
    </message>
    <message>
        <source>Servo: off</source>
        <translation>伺服：断开</translation>
    </message>
</context>
<context>
    <name>ModeButtons</name>
    <message>
        <source>Switch the controller to this mode (0x{byte})</source>
        <translation>将控制器切换到此模式（0x{byte}）</translation>
    </message>
</context>
<context>
    <name>Modes</name>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Homing</source>
        <translation>回零</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>调试</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>复位</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
</context>
<context>
    <name>MonitorViews</name>
    <message>
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>曲线</translation>
    </message>
    <message>
        <source>Arm &amp;camera</source>
        <translation>机械臂视角(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>正视(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>侧视(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>俯视(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Iso</source>
        <translation>等轴(&amp;I)</translation>
    </message>
    <message>
        <source>Fit the arm and the &amp;path</source>
        <translation>适应机械臂和路径(&amp;P)</translation>
    </message>
    <message>
        <source>The software renderer is used from the next start</source>
        <translation>下次启动时将使用软件渲染</translation>
    </message>
    <message>
        <source>Plot exported to {file}</source>
        <translation>曲线已导出到 {file}</translation>
    </message>
</context>
<context>
    <name>MotionConfirmation</name>
    <message>
        <source>The current joint angles are not known.</source>
        <translation>当前关节角度未知。</translation>
    </message>
    <message>
        <source>Now: {angles}</source>
        <translation>当前：{angles}</translation>
    </message>
    <message>
        <source>Reset drives every joint to 0°, from where it stands now.</source>
        <translation>复位会让每个关节从当前位置运动到 0°。</translation>
    </message>
    <message>
        <source>the program in slot T_0</source>
        <translation>文件槽 T_0 中的程序</translation>
    </message>
    <message>
        <source>the program “{name}” in slot T_0</source>
        <translation>文件槽 T_0 中的程序“{name}”</translation>
    </message>
    <message>
        <source>Run starts {program} and repeats it from its first line until stopped.</source>
        <translation>运行将启动{program}，并从第一行起循环执行，直到停止。</translation>
    </message>
    <message>
        <source>Homing runs the homing file oq: the arm moves as that file says, then it idles by itself.</source>
        <translation>回零将执行回零文件 oq：机械臂按该文件运动，结束后自动进入空闲模式。</translation>
    </message>
    <message>
        <source>Warning: the positions are not homed (the controller was soft-reset and its counters restarted wherever the arm stood): the angles it drives to are not where they should be. Run homing first.</source>
        <translation>警告：位置未回零（控制器已软复位，无论机械臂停在何处，计数器都已重新开始）：它将运动到的角度并不是应有的位置。请先执行回零。</translation>
    </message>
    <message>
        <source>The vendor documents no stop of reset mode: Esc or the red EMERGENCY STOP button sends the stops, and only a soft reset (0x18, where enabled) or the controller&apos;s own emergency stop is sure to end it.</source>
        <translation>厂家没有说明复位模式的停止方式：按 Esc 或红色“急停”按钮会发送停止指令，但只有软复位（0x18，已启用时）或控制器自身的急停才能确保结束复位。</translation>
    </message>
    <message>
        <source>Once it moves, Esc or the red EMERGENCY STOP button stops the arm.</source>
        <translation>运动开始后，按 Esc 或红色“急停”按钮可停止机械臂。</translation>
    </message>
    <message>
        <source>Is the arm&apos;s whole path clear?</source>
        <translation>机械臂的整个运动路径是否畅通无阻？</translation>
    </message>
    <message>
        <source>{mode} mode: the arm will move</source>
        <translation>{mode}模式：机械臂将会运动</translation>
    </message>
    <message>
        <source>Don&apos;t ask again until I disconnect</source>
        <translation>断开连接前不再询问</translation>
    </message>
</context>
<context>
    <name>NumberEditor</name>
    <message>
        <source>missing</source>
        <translation>缺失</translation>
    </message>
</context>
<context>
    <name>ParameterControllerIO</name>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file failed: {error}</source>
        <translation>读取控制器的参数文件失败：{error}</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <source>Compare with a parameter file</source>
        <translation>与参数文件比较</translation>
    </message>
    <message>
        <source>Parameter files (*.ini *.INI);;All files (*)</source>
        <translation>参数文件 (*.ini *.INI);;所有文件 (*)</translation>
    </message>
    <message>
        <source>{file} cannot be read: {error}</source>
        <translation>无法读取 {file}：{error}</translation>
    </message>
    <message>
        <source>There is no backup of the controller&apos;s parameter file yet in {folder}: one is kept each time a file is uploaded from the parameter form.</source>
        <translation>{folder} 中还没有控制器参数文件的备份：每次从参数表单上传文件时都会保存一份。</translation>
    </message>
    <message>
        <source>The newest backup cannot be used: {error}</source>
        <translation>最新的备份无法使用：{error}</translation>
    </message>
    <message>
        <source>Backup of {created}</source>
        <translation>{created} 的备份</translation>
    </message>
    <message>
        <source>The newest backup, {folder}, holds no parameter file.</source>
        <translation>最新的备份 {folder} 中没有参数文件。</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
</context>
<context>
    <name>ParameterForm</name>
    <message>
        <source>Click a field to read what it means.</source>
        <translation>点击一个字段查看其含义。</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Work it out from motor steps, driver microsteps and gear ratio</source>
        <translation>由电机步数、驱动器细分和减速比计算</translation>
    </message>
    <message>
        <source>Power-on angles and soft limits</source>
        <translation>上电角度和软件限位</translation>
    </message>
    <message>
        <source>Other keys</source>
        <translation>其他参数</translation>
    </message>
    <message>
        <source>Kept as they are; edit them in the raw view.</source>
        <translation>原样保留；可在原始文本视图中编辑。</translation>
    </message>
    <message>
        <source>{code}: {message}</source>
        <translation>{code}：{message}</translation>
    </message>
    <message>
        <source>line {line}: {code}: {message}</source>
        <translation>第 {line} 行：{code}：{message}</translation>
    </message>
    <message>
        <source>VE = _vpp·_vp/100 = {ve} pulses/s</source>
        <translation>VE = _vpp·_vp/100 = {ve} 脉冲/秒</translation>
    </message>
    <message>
        <source>J{joint} {speed} °/s</source>
        <translation>J{joint} {speed} °/s</translation>
    </message>
</context>
<context>
    <name>ParameterPage</name>
    <message>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>另存为…</translation>
    </message>
    <message>
        <source>Read from controller</source>
        <translation>从控制器读取</translation>
    </message>
    <message>
        <source>A file…</source>
        <translation>文件…</translation>
    </message>
    <message>
        <source>The controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>比较</translation>
    </message>
    <message>
        <source>Upload to controller…</source>
        <translation>上传到控制器…</translation>
    </message>
    <message>
        <source>Next problem</source>
        <translation>下一个问题</translation>
    </message>
    <message>
        <source>Go to the next field with a problem</source>
        <translation>转到下一个有问题的字段</translation>
    </message>
    <message>
        <source>Errors: {errors}, warnings: {warnings}. Upload refused until the errors are mended.</source>
        <translation>错误：{errors}，警告：{warnings}。改正错误之前不能上传。</translation>
    </message>
    <message>
        <source>Warnings: {warnings}, no errors.</source>
        <translation>警告：{warnings}，没有错误。</translation>
    </message>
    <message>
        <source>No problems found.</source>
        <translation>未发现问题。</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first</source>
        <translation>未连接：请先连接控制器</translation>
    </message>
    <message>
        <source>The file has errors ({errors}): mend them before uploading</source>
        <translation>文件有错误（{errors} 个）：上传前请先改正</translation>
    </message>
    <message>
        <source>Back up the controller&apos;s file, show the changes, upload and verify</source>
        <translation>备份控制器的文件，显示修改，上传并校验</translation>
    </message>
</context>
<context>
    <name>ParameterSourceLabel</name>
    <message>
        <source>The connected controller&apos;s own parameter file, read at {time}</source>
        <translation>已连接控制器自身的参数文件，读取于 {time}</translation>
    </message>
    <message>
        <source>Parameter file {path}</source>
        <translation>参数文件 {path}</translation>
    </message>
    <message>
        <source>controller (read {time})</source>
        <translation>控制器（{time} 读取）</translation>
    </message>
    <message>
        <source>file {name}</source>
        <translation>文件 {name}</translation>
    </message>
    <message>
        <source>vendor example, not this controller&apos;s</source>
        <translation>厂家示例，不是本控制器的</translation>
    </message>
    <message>
        <source>The vendor&apos;s example Parameter.ini shipped with RobotAnno Studio: degrees, soft limits and kinematics may not be this arm&apos;s.</source>
        <translation>RobotAnno Studio 随附的厂家示例 Parameter.ini：角度、软限位和运动学可能与本机械臂不符。</translation>
    </message>
    <message>
        <source>reading from the controller… {count} bytes</source>
        <translation>正在从控制器读取… {count} 字节</translation>
    </message>
    <message>
        <source>not confirmed for this controller ({what})</source>
        <translation>未针对本控制器确认（{what}）</translation>
    </message>
    <message>
        <source>Firmware: {line}</source>
        <translation>固件：{line}</translation>
    </message>
    <message>
        <source>Firmware: not known</source>
        <translation>固件：未知</translation>
    </message>
    <message>
        <source>Parameters: {what}</source>
        <translation>参数：{what}</translation>
    </message>
</context>
<context>
    <name>ParameterTabs</name>
    <message>
        <source>&amp;Open parameter file…</source>
        <translation>打开参数文件(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Edit the parameters in use</source>
        <translation>编辑正在使用的参数(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Read from controller</source>
        <translation>从控制器读取(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Commission to controller…</source>
        <translation>下发到控制器(&amp;C)…</translation>
    </message>
    <message>
        <source>Re&amp;store previous parameters…</source>
        <translation>恢复先前的参数(&amp;S)…</translation>
    </message>
    <message>
        <source>Parameter files (*.ini *.INI)</source>
        <translation>参数文件 (*.ini *.INI)</translation>
    </message>
    <message>
        <source>Open parameter file</source>
        <translation>打开参数文件</translation>
    </message>
    <message>
        <source>The file {path} does not exist (any more).</source>
        <translation>文件 {path} 不存在（已被移走或删除）。</translation>
    </message>
    <message>
        <source>Cannot open {path}: {reason}</source>
        <translation>无法打开 {path}：{reason}</translation>
    </message>
    <message>
        <source>The file of the parameters in use is not known: open it from disk.</source>
        <translation>正在使用的参数来自哪个文件未知：请从磁盘打开。</translation>
    </message>
    <message>
        <source>Controller parameters</source>
        <translation>控制器参数</translation>
    </message>
    <message>
        <source>Vendor example</source>
        <translation>厂家示例</translation>
    </message>
    <message>
        <source>Save parameter file as</source>
        <translation>参数文件另存为</translation>
    </message>
    <message>
        <source>Not saved to {path}: {reason}</source>
        <translation>未保存到 {path}：{reason}</translation>
    </message>
    <message>
        <source>{name} has unsaved changes. Save them?</source>
        <translation>{name} 有未保存的修改。是否保存？</translation>
    </message>
    <message>
        <source>These parameter files have unsaved changes. Save them?</source>
        <translation>这些参数文件有未保存的修改。是否保存？</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的修改</translation>
    </message>
    <message>
        <source>Replace the unsaved changes of {name} with the controller&apos;s file?</source>
        <translation>用控制器的文件替换 {name} 中未保存的修改吗？</translation>
    </message>
    <message>
        <source>Not saved yet</source>
        <translation>尚未保存</translation>
    </message>
    <message>
        <source>Parameter file: {where}</source>
        <translation>参数文件：{where}</translation>
    </message>
    <message>
        <source>Parameter file</source>
        <translation>参数文件</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>PathPreview</name>
    <message>
        <source>Path preview: {count} moves, then the program repeats itself</source>
        <translation>路径预览：{count} 段运动，之后程序重复执行</translation>
    </message>
    <message>
        <source>Path preview: the first {count} moves</source>
        <translation>路径预览：前 {count} 段运动</translation>
    </message>
</context>
<context>
    <name>PlotExport</name>
    <message>
        <source>Export the visible samples</source>
        <translation>导出可见的数据</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Export the plot as an image</source>
        <translation>将曲线导出为图片</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图片 (*.png)</translation>
    </message>
    <message>
        <source>An export is still being written.</source>
        <translation>上一次导出仍在写入。</translation>
    </message>
    <message>
        <source>Could not save {file}: {reason}</source>
        <translation>无法保存 {file}：{reason}</translation>
    </message>
</context>
<context>
    <name>PositionPanel</name>
    <message>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>pulses</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <source>Not homed</source>
        <translation>未回零</translation>
    </message>
    <message>
        <source>The controller was soft-reset (0x18): its counters restarted at the power-on angles wherever the arm stood. Run homing, or confirm that the arm stands at its power-on pose.</source>
        <translation>控制器已软复位（0x18）：无论机械臂停在何处，计数器都从上电角度重新开始。请执行回零，或确认机械臂正处于上电姿态。</translation>
    </message>
    <message>
        <source>Tool centre point (forward kinematics)</source>
        <translation>工具中心点（正运动学）</translation>
    </message>
    <message>
        <source>Read positions</source>
        <translation>读取位置</translation>
    </message>
    <message>
        <source>Asks the controller for J1…J6 (P=J1 … P=J6)</source>
        <translation>向控制器查询 J1…J6（P=J1 … P=J6）</translation>
    </message>
    <message>
        <source>Arm is at its power-on pose…</source>
        <translation>机械臂处于上电姿态…</translation>
    </message>
    <message>
        <source>Joint line (G00 J1=… J6=…)</source>
        <translation>关节指令（G00 J1=… J6=…）</translation>
    </message>
    <message>
        <source>Cartesian line (G20 X= Y= Z= A= B= C= D=)</source>
        <translation>直角坐标指令（G20 X= Y= Z= A= B= C= D=）</translation>
    </message>
    <message>
        <source>Sets the joint counters to the power-on angles (P J1=… P J6=…) and trusts them again</source>
        <translation>将关节计数器设为上电角度（P J1=… P J6=…）并重新信任位置</translation>
    </message>
    <message>
        <source>Only in debug mode: switch to Debug first.</source>
        <translation>仅在调试模式下可用：请先切换到调试模式。</translation>
    </message>
    <message>
        <source>Arm at its power-on pose</source>
        <translation>机械臂处于上电姿态</translation>
    </message>
    <message>
        <source>Does the arm stand exactly at its power-on pose ({pose})? The joint counters are then set to these angles, and Cartesian jogs and teaching are allowed again. If unsure, run homing instead.</source>
        <translation>机械臂是否正好处于上电姿态（{pose}）？确认后关节计数器将设为这些角度，并重新允许直角坐标点动和示教。如不确定，请改为执行回零。</translation>
    </message>
    <message>
        <source>The controller reported X Y Z; the joints are not known: our model is not checked.</source>
        <translation>控制器报告了 X Y Z；关节角未知：未校核我们的运动学模型。</translation>
    </message>
    <message>
        <source>Warning: the controller&apos;s Cartesian position differs from our forward kinematics by {distance} mm (controller X={cx} Y={cy} Z={cz}, ours X={ox} Y={oy} Z={oz}). The kinematic model may need adapting to this arm (protocol.md section 9).</source>
        <translation>警告：控制器的直角坐标位置与我们的正运动学相差 {distance} mm（控制器 X={cx} Y={cy} Z={cz}，我们 X={ox} Y={oy} Z={oz}）。运动学模型可能需要按这台机械臂调整（protocol.md 第 9 节）。</translation>
    </message>
    <message>
        <source>The controller&apos;s Cartesian position matches our model ({distance} mm)</source>
        <translation>控制器的直角坐标位置与我们的模型一致（{distance} mm）</translation>
    </message>
    <message>
        <source>Taught: {line}</source>
        <translation>已示教：{line}</translation>
    </message>
</context>
<context>
    <name>ProblemsModel</name>
    <message>
        <source>Code</source>
        <translation>代码</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>说明</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>行</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Quick fix: %1</source>
        <translation>快速修复：%1</translation>
    </message>
</context>
<context>
    <name>ProblemsPanel</name>
    <message>
        <source>Apply fix</source>
        <translation>应用修复</translation>
    </message>
    <message>
        <source>Fix all like it in the file</source>
        <translation>修复文件中所有同类问题</translation>
    </message>
</context>
<context>
    <name>PulsePlot</name>
    <message>
        <source>Pulses</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>pulses</source>
        <translation>脉冲</translation>
    </message>
    <message>
        <source>pulses/s</source>
        <translation>脉冲/秒</translation>
    </message>
    <message>
        <source>{minutes} min</source>
        <translation>{minutes} 分钟</translation>
    </message>
    <message>
        <source>How much of the past the plots show</source>
        <translation>曲线显示多长时间的历史</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Freeze the plots; positions are still recorded</source>
        <translation>冻结曲线；位置仍在记录</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <source>Keep the newest samples in view (zooming or panning stops it)</source>
        <translation>保持最新数据可见（缩放或平移会停止跟随）</translation>
    </message>
    <message>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <source>Save the samples of the visible time range as CSV</source>
        <translation>将可见时间范围内的数据保存为 CSV</translation>
    </message>
    <message>
        <source>PNG…</source>
        <translation>PNG…</translation>
    </message>
    <message>
        <source>Save the plot as shown as a PNG image</source>
        <translation>将当前显示的曲线保存为 PNG 图片</translation>
    </message>
    <message>
        <source>Show or hide J{joint}</source>
        <translation>显示或隐藏 J{joint}</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Move the mouse over the plot to read the values.</source>
        <translation>将鼠标移到曲线上读取数值。</translation>
    </message>
    <message>
        <source>{time}  no reading here</source>
        <translation>{time}  此处没有读数</translation>
    </message>
    <message>
        <source>{time}  no joint shown</source>
        <translation>{time}  没有显示任何关节</translation>
    </message>
    <message>
        <source>{time}  {values} pulses/s</source>
        <translation>{time}  {values} 脉冲/秒</translation>
    </message>
    <message>
        <source>{time}  {values} pulses</source>
        <translation>{time}  {values} 脉冲</translation>
    </message>
    <message>
        <source>No samples in the visible time range: nothing was exported.</source>
        <translation>可见时间范围内没有采样：未导出任何内容。</translation>
    </message>
</context>
<context>
    <name>PulsesHelper</name>
    <message>
        <source>Pulses per revolution of J{joint}</source>
        <translation>J{joint} 每圈脉冲数</translation>
    </message>
    <message>
        <source>The pulses the controller sends for one turn of the joint: motor steps per turn × driver microsteps × gear ratio.</source>
        <translation>关节转一圈控制器发出的脉冲数：电机每圈步数 × 驱动器细分 × 减速比。</translation>
    </message>
    <message>
        <source>e.g. 200</source>
        <translation>例如 200</translation>
    </message>
    <message>
        <source>Full steps per motor turn: 200 for a 1.8° motor</source>
        <translation>电机每圈整步数：1.8° 电机为 200</translation>
    </message>
    <message>
        <source>e.g. 16</source>
        <translation>例如 16</translation>
    </message>
    <message>
        <source>The microstep setting of the driver</source>
        <translation>驱动器的细分设置</translation>
    </message>
    <message>
        <source>e.g. 50 or 50.5</source>
        <translation>例如 50 或 50.5</translation>
    </message>
    <message>
        <source>Motor turns per turn of the joint</source>
        <translation>关节转一圈电机转的圈数</translation>
    </message>
    <message>
        <source>{pulses} pulses/rev</source>
        <translation>{pulses} 脉冲/圈</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Motor steps per turn:</source>
        <translation>电机每圈步数：</translation>
    </message>
    <message>
        <source>Driver microsteps:</source>
        <translation>驱动器细分：</translation>
    </message>
    <message>
        <source>Gear ratio:</source>
        <translation>减速比：</translation>
    </message>
    <message>
        <source>Pulses per revolution:</source>
        <translation>每圈脉冲数：</translation>
    </message>
    <message>
        <source>In the file now:</source>
        <translation>文件中当前值：</translation>
    </message>
    <message>
        <source>motor steps per turn</source>
        <translation>电机每圈步数</translation>
    </message>
    <message>
        <source>driver microsteps</source>
        <translation>驱动器细分</translation>
    </message>
    <message>
        <source>gear ratio</source>
        <translation>减速比</translation>
    </message>
    <message>
        <source>Enter the {name}.</source>
        <translation>请输入{name}。</translation>
    </message>
    <message>
        <source>The {name} must be a number above zero, not “{text}”.</source>
        <translation>{name}必须是大于零的数，而不是“{text}”。</translation>
    </message>
    <message>
        <source>Pulses per revolution must be whole: {product} = {pulses}. Choose microsteps that give a whole number with this gear ratio.</source>
        <translation>每圈脉冲数必须是整数：{product} = {pulses}。请选择与此减速比相乘得到整数的细分。</translation>
    </message>
    <message>
        <source>{product} = {pulses}, the same as in the file.</source>
        <translation>{product} = {pulses}，与文件中相同。</translation>
    </message>
    <message>
        <source>{product} = {pulses}.</source>
        <translation>{product} = {pulses}。</translation>
    </message>
</context>
<context>
    <name>ReadBox</name>
    <message>
        <source>Read the controller&apos;s parameters</source>
        <translation>读取控制器的参数</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file…</source>
        <translation>正在读取控制器的参数文件…</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s parameter file… {count} bytes</source>
        <translation>正在读取控制器的参数文件… {count} 字节</translation>
    </message>
</context>
<context>
    <name>ReadSlotDialog</name>
    <message>
        <source>Read a slot</source>
        <translation>读取文件槽</translation>
    </message>
    <message>
        <source>Choose a slot…</source>
        <translation>选择文件槽…</translation>
    </message>
    <message>
        <source>&amp;Read into a new tab</source>
        <translation>读入新标签页(&amp;R)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>Slot:</source>
        <translation>文件槽：</translation>
    </message>
    <message>
        <source>Choose the slot to read.</source>
        <translation>请选择要读取的文件槽。</translation>
    </message>
    <message>
        <source>Not connected, or a read is under way.</source>
        <translation>未连接，或正在读取中。</translation>
    </message>
    <message>
        <source>Reading {slot}…</source>
        <translation>正在读取 {slot}…</translation>
    </message>
    <message>
        <source>Reading failed: {error}</source>
        <translation>读取失败：{error}</translation>
    </message>
</context>
<context>
    <name>RestoreDialog</name>
    <message>
        <source>Restore from a backup</source>
        <translation>从备份恢复</translation>
    </message>
    <message>
        <source>&amp;Load and compare</source>
        <translation>载入并比较(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Restore ticked</source>
        <translation>恢复勾选项(&amp;R)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>A backup folder</source>
        <translation>备份文件夹</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
    <message>
        <source>Not a usable backup: {error}</source>
        <translation>不是可用的备份：{error}</translation>
    </message>
    <message>
        <source>Reading the controller&apos;s copies of {count} slots…</source>
        <translation>正在读取控制器中 {count} 个文件槽的内容…</translation>
    </message>
    <message>
        <source>Writing {count} slots…</source>
        <translation>正在写入 {count} 个文件槽…</translation>
    </message>
    <message>
        <source>Reading the controller failed: {error}</source>
        <translation>读取控制器失败：{error}</translation>
    </message>
    <message>
        <source>Restored and verified: {slots}.</source>
        <translation>已恢复并校验：{slots}。</translation>
    </message>
    <message>
        <source>The restore failed: {error}</source>
        <translation>恢复失败：{error}</translation>
    </message>
    <message>
        <source>{changed} of {count} slots differ from the backup; the changed ones are ticked. Tick what to restore.</source>
        <translation>{count} 个文件槽中有 {changed} 个与备份不同，已勾选不同的槽。请勾选要恢复的内容。</translation>
    </message>
    <message>
        <source>changed</source>
        <translation>已改变</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>未改变</translation>
    </message>
    <message>
        <source>(restored)</source>
        <translation>（已恢复）</translation>
    </message>
    <message>
        <source>{slot} (controller)</source>
        <translation>{slot}（控制器）</translation>
    </message>
    <message>
        <source>{slot} (backup)</source>
        <translation>{slot}（备份）</translation>
    </message>
</context>
<context>
    <name>RestoreOffer</name>
    <message>
        <source>Restore unsaved programs</source>
        <translation>恢复未保存的程序</translation>
    </message>
    <message>
        <source>RobotAnno Studio ended without saving these programs. Restore them?</source>
        <translation>RobotAnno Studio 上次退出时以下程序未保存。是否恢复？</translation>
    </message>
    <message>
        <source>never saved</source>
        <translation>从未保存</translation>
    </message>
    <message>
        <source>{title} ({where}, {lines} lines)</source>
        <translation>{title}（{where}，{lines} 行）</translation>
    </message>
    <message>
        <source>Restore all</source>
        <translation>全部恢复</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>丢弃</translation>
    </message>
</context>
<context>
    <name>RunToolbar</name>
    <message>
        <source>Pause (F7)</source>
        <translation>暂停（F7）</translation>
    </message>
    <message>
        <source>Continue (F8)</source>
        <translation>继续（F8）</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Executing line {line}</source>
        <translation>正在执行第 {line} 行</translation>
    </message>
</context>
<context>
    <name>SafetyPanel</name>
    <message>
        <source>Safety</source>
        <translation>安全</translation>
    </message>
    <message>
        <source>Limit switches, drive alarms:</source>
        <translation>限位开关与驱动器报警：</translation>
    </message>
    <message>
        <source>Soft limits:</source>
        <translation>软限位：</translation>
    </message>
    <message>
        <source>Brake:</source>
        <translation>抱闸：</translation>
    </message>
    <message>
        <source>Soft reset (0x18):</source>
        <translation>软复位（0x18）：</translation>
    </message>
    <message>
        <source>Soft limits off in the controller: enforced by RobotAnno Studio</source>
        <translation>控制器软限位已关闭：由 RobotAnno Studio 执行</translation>
    </message>
    <message>
        <source>Soft limits on</source>
        <translation>软限位已开启</translation>
    </message>
    <message>
        <source>V187</source>
        <translation>V187</translation>
    </message>
    <message>
        <source>on ({source})</source>
        <translation>开（{source}）</translation>
    </message>
    <message>
        <source>OFF ({source})</source>
        <translation>关（{source}）</translation>
    </message>
    <message>
        <source>on in the controller</source>
        <translation>控制器中已开启</translation>
    </message>
    <message>
        <source>OFF in the controller: enforced by this application</source>
        <translation>控制器中已关闭：由本软件执行</translation>
    </message>
    <message>
        <source>on</source>
        <translation>开</translation>
    </message>
    <message>
        <source>OFF</source>
        <translation>关</translation>
    </message>
    <message>
        <source>available</source>
        <translation>可用</translation>
    </message>
    <message>
        <source>not available: stop and idle</source>
        <translation>不可用：停止并进入空闲</translation>
    </message>
</context>
<context>
    <name>SingleInstance</name>
    <message>
        <source>RobotAnno Studio is already running: its window was brought to the front.</source>
        <translation>RobotAnno Studio 已在运行：已将其窗口切换到前台。</translation>
    </message>
    <message>
        <source>RobotAnno Studio is already running, but it did not answer. Close it (or end it in the Task Manager) and start again.</source>
        <translation>RobotAnno Studio 已在运行，但没有应答。请关闭它（或在任务管理器中结束它）后重新启动。</translation>
    </message>
</context>
<context>
    <name>SlotActions</name>
    <message>
        <source>&amp;Upload current program…</source>
        <translation>上传当前程序(&amp;U)…</translation>
    </message>
    <message>
        <source>&amp;Read a slot into a tab…</source>
        <translation>将文件槽读入标签页(&amp;R)…</translation>
    </message>
    <message>
        <source>&amp;Back up controller…</source>
        <translation>备份控制器(&amp;B)…</translation>
    </message>
    <message>
        <source>Re&amp;store from backup…</source>
        <translation>从备份恢复(&amp;S)…</translation>
    </message>
    <message>
        <source>Upload the program of the current tab to a controller slot (verified)</source>
        <translation>将当前标签页的程序上传到控制器文件槽（带校验）</translation>
    </message>
    <message>
        <source>Read a controller slot into a new tab</source>
        <translation>将控制器文件槽读入新标签页</translation>
    </message>
    <message>
        <source>Read the parameter file, oq and every slot into a backup folder</source>
        <translation>将参数文件、oq 和所有文件槽读入备份文件夹</translation>
    </message>
    <message>
        <source>Write chosen slots of a backup back to the controller</source>
        <translation>将备份中选定的文件槽写回控制器</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first</source>
        <translation>未连接：请先连接控制器</translation>
    </message>
    <message>
        <source>No program open to upload: open or write one first.</source>
        <translation>没有可上传的程序：请先打开或编写一个程序。</translation>
    </message>
    <message>
        <source>Reading {slot}…</source>
        <translation>正在读取 {slot}…</translation>
    </message>
    <message>
        <source>{slot} (controller)</source>
        <translation>{slot}（控制器）</translation>
    </message>
    <message>
        <source>{slot} read: {length} bytes.</source>
        <translation>已读取 {slot}：{length} 字节。</translation>
    </message>
    <message>
        <source>Reading the slot failed: {error}</source>
        <translation>读取文件槽失败：{error}</translation>
    </message>
</context>
<context>
    <name>SlotChoice</name>
    <message>
        <source>oq (homing file)</source>
        <translation>oq（回零文件）</translation>
    </message>
    <message>
        <source>INI (parameter file)</source>
        <translation>INI（参数文件）</translation>
    </message>
    <message>
        <source>T_0 (run file, ST)</source>
        <translation>T_0（运行文件，ST）</translation>
    </message>
</context>
<context>
    <name>SlotManagerPanel</name>
    <message>
        <source>Slot</source>
        <translation>文件槽</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>大小</translation>
    </message>
    <message>
        <source>Hash</source>
        <translation>哈希</translation>
    </message>
    <message>
        <source>Last from this PC</source>
        <translation>本机最近操作</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Read &amp;all</source>
        <translation>全部读取(&amp;A)</translation>
    </message>
    <message>
        <source>Read every slot from the controller (about half a minute)</source>
        <translation>从控制器读取所有文件槽（约半分钟）</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>打开(&amp;O)</translation>
    </message>
    <message>
        <source>Read the selected slot into a new tab</source>
        <translation>将所选文件槽读入新标签页</translation>
    </message>
    <message>
        <source>&amp;Upload current here</source>
        <translation>将当前程序上传到此处(&amp;U)</translation>
    </message>
    <message>
        <source>Upload the program of the current tab to the selected slot</source>
        <translation>将当前标签页的程序上传到所选文件槽</translation>
    </message>
    <message>
        <source>written {when}</source>
        <translation>{when} 写入</translation>
    </message>
    <message>
        <source>read {when}</source>
        <translation>{when} 读取</translation>
    </message>
    <message>
        <source>Drifted</source>
        <translation>已偏离</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>空</translation>
    </message>
    <message>
        <source>As read</source>
        <translation>与读取时一致</translation>
    </message>
    <message>
        <source>Not read</source>
        <translation>未读取</translation>
    </message>
    <message>
        <source>The controller&apos;s {slot} holds {size} bytes ({hash}); this PC wrote {written} bytes ({written_hash}) there on {when}: changed since, by someone or something else.</source>
        <translation>控制器的 {slot} 中有 {size} 字节（{hash}）；本机于 {when} 在此写入了 {written} 字节（{written_hash}）：此后已被他人或其他程序修改。</translation>
    </message>
    <message>
        <source>Reading every slot…</source>
        <translation>正在读取所有文件槽…</translation>
    </message>
    <message>
        <source>Reading every slot: {done} of {total}…</source>
        <translation>正在读取所有文件槽：{done} / {total}…</translation>
    </message>
    <message>
        <source>Read {count} slots: {stored} hold a file, {drifted} drifted.</source>
        <translation>已读取 {count} 个文件槽：{stored} 个有文件，{drifted} 个已偏离。</translation>
    </message>
    <message>
        <source>Reading the slots failed: {error}</source>
        <translation>读取文件槽失败：{error}</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
</context>
<context>
    <name>SpeedControl</name>
    <message>
        <source> pulses/s</source>
        <translation> 脉冲/秒</translation>
    </message>
    <message>
        <source> pulses/s²</source>
        <translation> 脉冲/秒²</translation>
    </message>
    <message>
        <source>not confirmed</source>
        <translation>未确认</translation>
    </message>
    <message>
        <source>confirming…</source>
        <translation>正在确认…</translation>
    </message>
    <message>
        <source>✔ confirmed</source>
        <translation>✔ 已确认</translation>
    </message>
    <message>
        <source>✘ controller has {value}</source>
        <translation>✘ 控制器中为 {value}</translation>
    </message>
    <message>
        <source>✘ no reply: not confirmed</source>
        <translation>✘ 无应答：未确认</translation>
    </message>
</context>
<context>
    <name>SpeedPanel</name>
    <message>
        <source>Speed VE</source>
        <translation>速度 VE</translation>
    </message>
    <message>
        <source>Acceleration AC</source>
        <translation>加速度 AC</translation>
    </message>
    <message>
        <source>Deceleration DE</source>
        <translation>减速度 DE</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <source>Send the preset&apos;s VE, AC and DE to the controller</source>
        <translation>将预设的 VE、AC、DE 发送到控制器</translation>
    </message>
    <message>
        <source>Save current values</source>
        <translation>保存当前值</translation>
    </message>
    <message>
        <source>Store the values shown above as this preset</source>
        <translation>将上面显示的值保存为此预设</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>预设：</translation>
    </message>
    <message>
        <source>P commands are debug commands: switch to debug mode to change them.</source>
        <translation>P 指令是调试指令：请切换到调试模式后再修改。</translation>
    </message>
    <message>
        <source>Joint speed of the fastest joint, J{joint} ({pulses} pulses per revolution)</source>
        <translation>最快关节 J{joint} 的关节速度（每圈 {pulses} 个脉冲）</translation>
    </message>
    <message>
        <source>J{joint}: {value} {unit}</source>
        <translation>J{joint}：{value} {unit}</translation>
    </message>
    <message>
        <source>Slow</source>
        <translation>慢速</translation>
    </message>
    <message>
        <source>Normal</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>Fast</source>
        <translation>快速</translation>
    </message>
</context>
<context>
    <name>TeachAction</name>
    <message>
        <source>Teach point</source>
        <translation>示教点</translation>
    </message>
    <message>
        <source>Sends 0 (stop, report the position) and inserts the position as a program line (Ctrl+T)</source>
        <translation>发送 0（停止并报告位置），并把该位置作为一行程序插入（Ctrl+T）</translation>
    </message>
    <message>
        <source>Teach failed: {error}</source>
        <translation>示教失败：{error}</translation>
    </message>
    <message>
        <source>Teach failed: the controller&apos;s position {text} has no joint solution in our model</source>
        <translation>示教失败：控制器的位置 {text} 在我们的模型中没有关节解</translation>
    </message>
</context>
<context>
    <name>TrafficView</name>
    <message>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Copy the selected records as text</source>
        <translation>将选中的记录复制为文本</translation>
    </message>
</context>
<context>
    <name>TransferRate</name>
    <message>
        <source>{rate} B/s, {left} s left</source>
        <translation>{rate} 字节/秒，剩余 {left} 秒</translation>
    </message>
</context>
<context>
    <name>TrialLauncher</name>
    <message>
        <source>Try on simulator: open a program first.</source>
        <translation>在仿真器上试运行：请先打开一个程序。</translation>
    </message>
</context>
<context>
    <name>TryOnSimulator</name>
    <message>
        <source>Try on simulator</source>
        <translation>在仿真器上试运行</translation>
    </message>
    <message>
        <source>Simulator — no real controller is touched</source>
        <translation>仿真器 — 不会操作任何真实控制器</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>实时</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Continue after a pause of the program (STO)</source>
        <translation>程序暂停（STO）后继续</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <source>Inputs (pressed: high, reads 1)</source>
        <translation>输入（按下：高电平，读数为 1）</translation>
    </message>
    <message>
        <source>Input {n} (P{n}): high while pressed in</source>
        <translation>输入 {n}（P{n}）：按下时为高电平</translation>
    </message>
    <message>
        <source>Not started: {reason}</source>
        <translation>未启动：{reason}</translation>
    </message>
    <message>
        <source>Starting the simulator…</source>
        <translation>正在启动仿真器…</translation>
    </message>
    <message>
        <source>stopped before the program started</source>
        <translation>程序开始前已停止</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>正在停止…</translation>
    </message>
    <message>
        <source>the window was closed</source>
        <translation>窗口已关闭</translation>
    </message>
    <message>
        <source>failed: {error}</source>
        <translation>失败：{error}</translation>
    </message>
    <message>
        <source>failed: no simulated controller behind the private port</source>
        <translation>失败：专用端口后没有仿真控制器</translation>
    </message>
    <message>
        <source>Running on the simulator…</source>
        <translation>正在仿真器上运行…</translation>
    </message>
    <message>
        <source>Trial over: no real controller was touched.</source>
        <translation>试运行结束：没有操作任何真实控制器。</translation>
    </message>
    <message>
        <source>The trial ended: {why}.</source>
        <translation>试运行结束：{why}。</translation>
    </message>
    <message>
        <source>Stopped with the Stop button.</source>
        <translation>已用停止按钮停止。</translation>
    </message>
    <message>
        <source>Lines executed: {n}</source>
        <translation>已执行行数：{n}</translation>
    </message>
    <message>
        <source>Time taken (simulated): {s} s</source>
        <translation>用时（仿真）：{s} 秒</translation>
    </message>
    <message>
        <source>Registers changed: {changes}</source>
        <translation>改变的寄存器：{changes}</translation>
    </message>
    <message>
        <source>Registers changed: none</source>
        <translation>改变的寄存器：无</translation>
    </message>
    <message>
        <source>Alarms: {alarms}</source>
        <translation>报警：{alarms}</translation>
    </message>
    <message>
        <source>Soft limits are off in the parameter file (_sIRQ=1): on the arm, the controller would not stop a move beyond them.</source>
        <translation>参数文件中软限位已关闭（_sIRQ=1）：在真实机械臂上，控制器不会阻止超出软限位的运动。</translation>
    </message>
    <message>
        <source>Alarms: none</source>
        <translation>报警：无</translation>
    </message>
    <message>
        <source>The program&apos;s tab was closed: open it again and try it from there.</source>
        <translation>程序的标签页已关闭：请重新打开并从那里试运行。</translation>
    </message>
</context>
<context>
    <name>UploadDialog</name>
    <message>
        <source>Upload a program</source>
        <translation>上传程序</translation>
    </message>
    <message>
        <source>Choose a slot…</source>
        <translation>选择文件槽…</translation>
    </message>
    <message>
        <source>Slot:</source>
        <translation>文件槽：</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>名称：</translation>
    </message>
    <message>
        <source>Header:</source>
        <translation>文件头：</translation>
    </message>
    <message>
        <source>Upload in spite of the errors</source>
        <translation>仍然上传（忽略错误）</translation>
    </message>
    <message>
        <source>&amp;Upload</source>
        <translation>上传(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Cancel upload</source>
        <translation>取消上传(&amp;C)</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>关闭(&amp;L)</translation>
    </message>
    <message>
        <source>Not connected: connect to a controller first.</source>
        <translation>未连接：请先连接控制器。</translation>
    </message>
    <message>
        <source>The controller is running a program or homing: an upload would stop it. Stop it first (Idle).</source>
        <translation>控制器正在运行程序或回零：上传会中断它。请先停止（空闲）。</translation>
    </message>
    <message>
        <source>Choose the slot to write.</source>
        <translation>请选择要写入的文件槽。</translation>
    </message>
    <message>
        <source>The file needs a name: the controller stores it with the program.</source>
        <translation>文件需要名称：控制器会将其与程序一起保存。</translation>
    </message>
    <message>
        <source>Checking the program…</source>
        <translation>正在检查程序…</translation>
    </message>
    <message>
        <source>Errors the checker reports: {count}. Fix them (see Problems), or tick the override.</source>
        <translation>检查器报告的错误：{count} 个。请修正（见“问题”面板），或勾选忽略错误。</translation>
    </message>
    <message>
        <source>Errors the checker reports in this program: {count}.</source>
        <translation>检查器报告此程序的错误：{count} 个。</translation>
    </message>
    <message>
        <source>Errors the checker reports in this program: {count}. The controller may stop on them or move in a way you did not mean. Upload all the same?</source>
        <translation>检查器报告此程序的错误：{count} 个。控制器可能会因此停止，或以非预期的方式运动。仍然上传吗？</translation>
    </message>
    <message>
        <source>This program cannot be sent: {reason}</source>
        <translation>此程序无法发送：{reason}</translation>
    </message>
    <message>
        <source>WR={slot}, {name}, {length} bytes ({encoding})</source>
        <translation>WR={slot}，{name}，{length} 字节（{encoding}）</translation>
    </message>
    <message>
        <source>The checker reports no errors.</source>
        <translation>检查器未报告错误。</translation>
    </message>
    <message>
        <source>Upload with errors?</source>
        <translation>带错误上传？</translation>
    </message>
    <message>
        <source>Sending to {slot}…</source>
        <translation>正在发送到 {slot}…</translation>
    </message>
    <message>
        <source>Cancelling: the controller drops the incomplete file after its 2 s timeout, and {slot} keeps what it held.</source>
        <translation>正在取消：控制器会在 2 秒超时后丢弃不完整的文件，{slot} 保持原有内容。</translation>
    </message>
    <message>
        <source>Verifying: reading {slot} back…</source>
        <translation>正在校验：回读 {slot}…</translation>
    </message>
    <message>
        <source>Uploaded and verified: {slot} holds “{name}”, {length} bytes, the same as sent.</source>
        <translation>已上传并校验：{slot} 中为“{name}”，{length} 字节，与发送内容一致。</translation>
    </message>
    <message>
        <source>Upload cancelled: {slot} keeps what it held before.</source>
        <translation>上传已取消：{slot} 保持原有内容。</translation>
    </message>
    <message>
        <source>The controller&apos;s copy differs from the program ({error}): the diff shows where. Upload again.</source>
        <translation>控制器中的内容与程序不同（{error}）：差异视图显示了不同之处。请重新上传。</translation>
    </message>
    <message>
        <source>{slot} (controller)</source>
        <translation>{slot}（控制器）</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>已发送</translation>
    </message>
    <message>
        <source>Upload failed: {error}</source>
        <translation>上传失败：{error}</translation>
    </message>
</context>
<context>
    <name>WindowMenus</name>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Connection</source>
        <translation>连接(&amp;C)</translation>
    </message>
    <message>
        <source>C&amp;ontroller</source>
        <translation>控制器(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Slots</source>
        <translation>文件槽(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Parameters</source>
        <translation>参数(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About RobotAnno Studio</source>
        <translation>关于 RobotAnno Studio(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>新建(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Close tab</source>
        <translation>关闭标签页(&amp;C)</translation>
    </message>
    <message>
        <source>Use a &amp;parameter file…</source>
        <translation>使用参数文件(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Connect / disconnect</source>
        <translation>连接 / 断开(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Refresh ports</source>
        <translation>刷新端口(&amp;R)</translation>
    </message>
    <message>
        <source>Reconnect &amp;automatically</source>
        <translation>自动重连(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Emergency stop</source>
        <translation>急停(&amp;E)</translation>
    </message>
    <message>
        <source>{mode} mode</source>
        <translation>{mode}模式</translation>
    </message>
    <message>
        <source>&amp;Read the controller&apos;s parameters</source>
        <translation>读取控制器参数(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <source>C&amp;ontinue</source>
        <translation>继续(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Try on simulator…</source>
        <translation>在仿真器上试运行(&amp;T)…</translation>
    </message>
    <message>
        <source>Upload…</source>
        <translation>上传…</translation>
    </message>
    <message>
        <source>Try on simulator</source>
        <translation>在仿真器上试运行</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Layouts</source>
        <translation>布局</translation>
    </message>
</context>
<context>
    <name>dialog</name>
    <message>
        <source>Folder:</source>
        <translation>文件夹：</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>选择…</translation>
    </message>
</context>
</TS>
