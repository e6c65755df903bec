<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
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
        <source>Soft reset (0x18): resets the controller in every mode</source>
        <translation>软复位（0x18）：任何模式下都可重启控制器</translation>
    </message>
    <message>
        <source>Stop (0) and idle (0x10); soft reset is off in the parameter file</source>
        <translation>停止（0）并进入空闲（0x10）；参数文件中软复位未开启</translation>
    </message>
    <message>
        <source>{how}. Key: Esc</source>
        <translation>{how}。按键：Esc</translation>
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
        <source>Program: taught points are inserted at the cursor</source>
        <translation>程序：示教点插入到光标处</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>安全</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Connection</source>
        <translation>连接(&amp;C)</translation>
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
        <source>C&amp;ontroller</source>
        <translation>控制器(&amp;O)</translation>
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
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <source>C&amp;ontinue</source>
        <translation>继续(&amp;O)</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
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
        <source>About RobotAnno Studio</source>
        <translation>关于 RobotAnno Studio</translation>
    </message>
    <message>
        <source>RobotAnno Studio {version}
Kinematics: {backend}</source>
        <translation>RobotAnno Studio {version}
运动学：{backend}</translation>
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
    <message>
        <source>{job} failed: {error}</source>
        <translation>{job} 失败：{error}</translation>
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
    <name>TrafficLog</name>
    <message>
        <source>Open log folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the folder of the traffic log, to send it to support</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
