"""The simulated RobotAnno controller: bytes in, bytes out, modes, files, time.

Thread-safe behind one lock; it knows nothing of ports (cable.py carries its bytes)."""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable
from enum import Enum, auto

from app.device import conventions
from app.device.messages import ControlByte, Mode
from app.device.simulator import commands as c
from app.device.simulator.clock import Clock, ManualClock
from app.device.simulator.file_mode import FileTransfer
from app.device.simulator.line_executor import DebugExecutor
from app.device.simulator.machine import Deferred, Machine
from app.device.simulator.motion import Activity
from app.device.simulator.program_runner import PROGRAM_STEPS_PER_TICK, ProgramRunner, StepEvent
from app.device.simulator.slots import HOMING, INI, RUN_FILE, Slot, all_slots, parse_slot_name
from app.device.simulator.store import MemoryStore, StateStore, StoredFile, parameter_values
from app.program.parsed import Program
from app.program.parser import parse_program
from app.robot.params.document import ParamDocument, vendor_document
from app.robot.params.model import ParameterError, RobotParameters

STEP_S = 0.001  # motion is stepped in 1 ms ticks
LINE_MAX = 4096
_MODE_BYTES = {m.value: m for m in Mode}
_STOP, _SKIP = ord("0"), ord(".")
_LF = 0x0A
_CONTINUE = frozenset([(Mode.RUN, ControlByte.RUN.value), (Mode.HOMING, ControlByte.HOMING.value)])


class Pause(Enum):
    """How run or homing mode was stopped: `0` runs the interrupted instruction again on continue, `.`
    goes on with the next one."""

    REPEAT = auto()
    SKIP = auto()


def _parameters_from_ini(body: bytes, base: RobotParameters | None) -> RobotParameters | None:
    try:
        return ParamDocument.from_bytes(body).parameters(base=base)
    except (ParameterError, ValueError, UnicodeError):
        return None


class SimulatedController:
    """Feed it the host's bytes with `receive`; what it sends goes to the sink set with `attach`.

    Time: with a ManualClock call `advance(seconds)`; with the wall clock a ticker calls `catch_up()`.
    Every public method takes `lock`."""

    def __init__(
        self,
        store: StateStore | None = None,
        clock: Clock | None = None,
        *,
        step_s: float = STEP_S,
    ) -> None:
        self.lock = threading.RLock()
        self._received = 0
        self._received_changed = threading.Condition(self.lock)
        self._store: StateStore = store if store is not None else MemoryStore()
        self._clock: Clock = clock if clock is not None else ManualClock()
        self._step_s = step_s
        self._time = self._clock.now()
        self._sink: Callable[[bytes], None] | None = None
        self._slots: dict[Slot, StoredFile] = {}
        self._load_flash()
        self.machine = Machine(self._flash_params, self._load_pulses(), self._send_text)
        self._debug = DebugExecutor(self.machine, self._send)
        self._programs: dict[Slot, tuple[bytes, Program]] = {}
        self._runner = ProgramRunner(self.machine, self._send_text, self._run_file, lambda: self._time)
        self._budget = PROGRAM_STEPS_PER_TICK
        self._files = FileTransfer(_FlashAccess(self._slots, self._write_file), self._send)
        self._mode = Mode.IDLE
        self._line = bytearray()
        self._queue: deque[bytes] = deque()
        self._current: Activity | None = None
        self._pause: Pause | None = None
        self._interrupted: Activity | None = None
        self._continue_requested = False
        self._teach_pending = False
        self._reset_move: Activity | None = None
        self.soft_resets = 0
        self._program_span: tuple[float, float | None] | None = None  # run/homing entered, left

    # --- flash --------------------------------------------------------------------------------
    def _load_flash(self) -> None:
        for slot in all_slots():
            stored = self._store.load_slot(slot)
            if stored is not None:
                self._slots[slot] = stored
        vendor = vendor_document()
        if INI not in self._slots:
            self._slots[INI] = StoredFile(b"Parameter.ini", vendor.body_bytes())
        vendor_params = vendor.parameters()
        params: RobotParameters | None = None
        values = self._store.load_parameters()
        if values is not None:
            try:
                params = RobotParameters.from_values(values)
            except ParameterError:
                params = None
        if params is None:
            params = _parameters_from_ini(self._slots[INI].body, vendor_params) or vendor_params
        self._flash_params = params

    def _load_pulses(self) -> list[float]:
        joints = self._store.load_position() or self._flash_params.power_on_angles
        ppr = self._flash_params.pulses_per_rev
        return [d * ppr[j] / 360.0 for j, d in enumerate(joints)]

    def _write_file(self, slot: Slot, name: bytes, body: bytes) -> None:
        stored = StoredFile(name, body)
        self._store.save_slot(slot, stored)
        self._slots[slot] = stored
        if slot == INI:
            params = _parameters_from_ini(body, self.machine.params)
            if params is not None:
                self._flash_params = params
                self._store.save_parameters(parameter_values(params))
                self.machine.apply_parameters(params)

    # --- wiring -------------------------------------------------------------------------------
    def attach(self, sink: Callable[[bytes], None] | None) -> None:
        """Where the controller's bytes go (one line at a time: the last one attached wins)."""
        with self.lock:
            self._sink = sink

    def _send(self, data: bytes) -> None:
        if self._sink is not None and data:
            self._sink(data)

    def _send_text(self, text: str | bytes) -> None:
        data = text if isinstance(text, bytes) else text.encode("ascii")
        self._send(data + conventions.EOL)

    # --- what tests and views read ------------------------------------------------------------
    @property
    def clock(self) -> Clock:
        return self._clock

    @property
    def now(self) -> float:
        with self.lock:
            return self._time

    @property
    def mode(self) -> Mode:
        with self.lock:
            return self._mode

    @property
    def bytes_received(self) -> int:
        """Every byte that has reached the controller since it was made (a UART's receive counter)."""
        with self.lock:
            return self._received

    def wait_received(self, count: int, timeout: float) -> bool:
        """Wait (on another thread than the host's writer) until `count` bytes have arrived in all; False
        after `timeout` s. On a manual clock a test lets time pass only once what the host wrote is here:
        a host records its bytes just before it writes them, so a stop it shows as sent may still be on
        its way."""
        with self._received_changed:
            return self._received_changed.wait_for(lambda: self._received >= count, timeout)

    @property
    def joints_deg(self) -> tuple[float, ...]:
        with self.lock:
            return self.machine.joints_deg

    @property
    def joints_pulses(self) -> tuple[float, ...]:
        with self.lock:
            return tuple(self.machine.engine.positions)

    @property
    def parameters(self) -> RobotParameters:
        with self.lock:
            return self.machine.params

    @property
    def at_rest(self) -> bool:
        with self.lock:
            return self.machine.at_rest

    @property
    def paused(self) -> bool:
        with self.lock:
            return self._pause is not None

    @property
    def program_span(self) -> tuple[float, float | None] | None:
        """When run or homing mode was last entered and left (controller seconds; None while in it), or
        None before the first run: the simulated time a program took."""
        with self.lock:
            return self._program_span

    def registers(self) -> tuple[int | float, ...]:
        """V0 … V511 as they stand."""
        with self.lock:
            return tuple(self.machine.registers.values)

    def slot(self, slot: Slot | str) -> StoredFile | None:
        """What a slot holds (None: never written); `slot` a Slot or its name (`T_5`, `ST`, `INI`, `oq`)."""
        key = slot if isinstance(slot, Slot) else parse_slot_name(slot)
        with self.lock:
            return None if key is None else self._slots.get(key)

    def set_input(self, index: int, level: bool) -> None:
        """Input pin i00…i15 high (True: open, lamp dark, reads 1) or low (held, lamp lit, reads 0); a
        program waiting on it goes on at once."""
        if not 0 <= index < len(self.machine.pins.inputs):
            raise ValueError(f"input {index} does not exist: i00 … i15")
        with self.lock:
            self.machine.pins.inputs[index] = bool(level)
            self._after_change()

    def set_home_position(self, joint: int, degrees: float | None) -> None:
        """Where the HOME sensor of joint 1…6 (HM0…HM5) reads low: within ±0.5° of `degrees` (None: no
        sensor, never found). By default at the power-on angle `_rePosJ#`."""
        if not 1 <= joint <= len(self.machine.pins.home_positions):
            raise ValueError(f"joint {joint} does not exist: J1 … J6")
        with self.lock:
            self.machine.pins.home_positions[joint - 1] = degrees

    @property
    def com2_sent(self) -> list[bytes]:
        """What programs sent on serial port 2 (`G09 COM2=…`, `G09 COM2 10H`), oldest first."""
        with self.lock:
            return list(self.machine.com2)

    # --- time ---------------------------------------------------------------------------------
    def advance(self, seconds: float) -> None:
        """Let `seconds` of simulated time pass (manual clock only), in ticks of at most STEP_S."""
        clock = self._clock
        if not isinstance(clock, ManualClock):
            raise RuntimeError("advance() needs a manual clock; the wall clock runs by itself")
        with self.lock:
            clock.advance(seconds)
            self._run_until(clock.now())

    def catch_up(self) -> None:
        """Simulate up to the clock's present (the ticker's call)."""
        with self.lock:
            self._run_until(self._clock.now())

    def _run_until(self, t: float) -> None:
        while t - self._time > 1e-9:
            dt = min(self._step_s, t - self._time)
            self._time += dt
            self._tick(dt)
        if t > self._time:
            self._time = t

    def _tick(self, dt: float) -> None:
        self._budget = PROGRAM_STEPS_PER_TICK
        self.machine.step(dt)
        if self._mode is Mode.FILE:
            self._files.tick(self._time)
            self._leave_file_mode_if_done()
        self._after_change()

    # --- bytes from the host ------------------------------------------------------------------
    def receive(self, data: bytes) -> None:
        """Bytes arriving from the host, now (on the wall clock, the simulation first catches up)."""
        with self.lock:
            self._run_until(self._clock.now())
            for byte in data:
                self._on_byte(byte)
            self._after_change()
            self._received += len(data)
            self._received_changed.notify_all()

    def _on_byte(self, byte: int) -> None:
        if byte == ControlByte.SOFT_RESET and self.machine.params.soft_reset_enabled:
            self._soft_reset()
            return
        if byte == ControlByte.SOFT_RESET and self._mode is not Mode.FILE:
            return  # disabled by the parameter file: ignored (in a file body it is a body byte)
        if self._mode is Mode.FILE:
            self._files.on_byte(byte, self._time)
            self._leave_file_mode_if_done()
            return
        if byte in _MODE_BYTES or byte == ControlByte.QUERY:
            self._on_control(byte)
            return
        if not self._line and byte in (_STOP, _SKIP):
            self._on_stop(Pause.REPEAT if byte == _STOP else Pause.SKIP)
            return
        if byte == _LF:
            line = bytes(self._line).removesuffix(b"\r")
            self._line.clear()
            if line.strip():
                self._on_line(line)
            return
        if len(self._line) < LINE_MAX:
            self._line.append(byte)

    def _on_control(self, byte: int) -> None:
        mode = self._mode
        if byte == ControlByte.QUERY:
            self._send(bytes([mode.value]))
        elif byte == ControlByte.IDLE:
            self._request_idle()
        elif mode is Mode.IDLE:
            self._enter(_MODE_BYTES[byte])
        elif (mode, byte) in _CONTINUE and self._pause is not None:
            self._continue_requested = True

    def _request_idle(self) -> None:
        mode = self._mode
        if mode is Mode.DEBUG:
            self.machine.stop_all()
            self._drop_lines()
            self._mode = Mode.IDLE
        elif mode in (Mode.RUN, Mode.HOMING) and self._pause is not None and self.machine.at_rest:
            # [convention] only once paused with 0x30 and every axis has come to rest; else ignored
            self._go_idle()

    def _go_idle(self) -> None:
        if self._program_span is not None and self._program_span[1] is None:
            self._program_span = (self._program_span[0], self._time)
        self._drop_lines()
        self._pause = None
        self._runner.load(None)
        self._mode = Mode.IDLE

    def _enter(self, mode: Mode) -> None:
        self._line.clear()
        if mode is Mode.RESET:
            move = self.machine.move_joints(conventions.RESET_TARGET_DEG)
            if move is None:
                return  # refused (servo off, a limit): stays idle, the refusal was answered
            self._reset_move = move
        if mode is Mode.FILE:
            self._files.reset()
        # [convention] a slot that holds no program (or only blank and comment lines) runs nothing: the
        # mode stays, serial lines run
        slot = {Mode.RUN: RUN_FILE, Mode.HOMING: HOMING}.get(mode)
        self._runner.load(self._program(slot) if slot is not None else None)
        self._mode = mode
        if slot is not None:
            self._program_span = (self._time, None)

    def _on_stop(self, pause: Pause) -> None:
        mode = self._mode
        if mode is Mode.DEBUG:
            self.machine.stop_all()
            self._drop_lines()
            self._teach_pending = pause is Pause.REPEAT
        elif mode in (Mode.RUN, Mode.HOMING):
            current = self._current
            if current is not None and not current.finished and self._pause is None:
                self._interrupted = current
            self._pause = pause
            self._continue_requested = False
            self.machine.stop_all()

    def _on_line(self, line: bytes) -> None:
        if self._mode not in (Mode.DEBUG, Mode.RUN, Mode.HOMING):
            return  # [convention] lines arriving in idle (and reset) mode are ignored
        command = c.parse_debug_line(line)
        if self._taken_at_once(command):
            assert command is not None
            # [convention] read as it arrives, also while a move or a program line runs (protocol.md
            # section 3): the lines before it that can run now go first, those held back by a move stay
            self._run_lines()
            self._debug.execute(command, line)
            return
        self._queue.append(line)

    def _taken_at_once(self, command: c.DebugCommand | None) -> bool:
        """Queries in every mode that takes lines; in debug mode jogs and `J#0` too (motion lines and
        settings wait for the move in progress)."""
        if isinstance(command, c.Query):
            return True
        return self._mode is Mode.DEBUG and isinstance(command, c.Jog | c.JogStop | c.CartesianJog)

    def _drop_lines(self) -> None:
        self._queue.clear()
        self._runner.drop_injected()
        self._current = None
        self._interrupted = None
        self._continue_requested = False

    # --- what follows any change --------------------------------------------------------------
    def _after_change(self) -> None:
        m = self.machine
        if self._mode is Mode.RESET and self._reset_move is not None and self._reset_move.finished:
            self._reset_move = None
            self._mode = Mode.IDLE
        if self._continue_requested and m.at_rest:
            self._continue()
        self._run_lines()
        if self._teach_pending and m.at_rest:
            self._teach_pending = False
            text = m.teach_text()
            self._send_text(text if text is not None else conventions.format_error("0"))
        if m.at_rest:
            self._store.save_position(m.joints_deg)  # the stores skip a position they hold already

    def _continue(self) -> None:
        self._continue_requested = False
        pause, self._pause = self._pause, None
        interrupted, self._interrupted = self._interrupted, None
        self._current = None
        if pause is not Pause.REPEAT or interrupted is None:
            return
        if isinstance(interrupted, Deferred):
            # [convention] a move runs again to the same target (a relative move is not added twice)
            self._current = interrupted.remaining()
            self.machine.engine.start(self._current)
        else:
            self._runner.rewind()  # a wait or a seek runs again from its start

    def _run_lines(self) -> None:
        """Debug commands, serial program lines and the program's instructions, each once what the one
        before started has finished: serial lines go first, at the next instruction boundary. (Queries,
        jogs and `J#0` do not wait here: `_on_line` takes them at once.)"""
        runner = self._runner
        while self._mode in (Mode.DEBUG, Mode.RUN, Mode.HOMING) and self._pause is None:
            current = self._current
            if current is not None:
                if not current.finished:
                    return
                self._current = None
                if runner.finished(current) and self._mode is not Mode.DEBUG:
                    self._pause = Pause.SKIP
                    return
            program_mode = self._mode is not Mode.DEBUG
            if not program_mode and not runner.has_injected:
                if not self._queue:
                    return
                line = self._queue.popleft()
                command = c.parse_debug_line(line)
                if command is not None:
                    self._current = self._debug.execute(command, line)
                    continue
                runner.inject(line)
            if program_mode:
                while self._queue:
                    runner.inject(self._queue.popleft())
                if not runner.has_injected:
                    if runner.empty or self._budget <= 0:
                        return
                    self._budget -= 1
            stepped = runner.step(program_mode)
            match stepped.event:
                case StepEvent.ACTIVITY:
                    self._current = stepped.activity
                case StepEvent.PAUSE:
                    self._pause = Pause.SKIP
                case StepEvent.EXIT:
                    self.machine.stop_all()
                    self._go_idle()
                case StepEvent.END:
                    if self._mode is Mode.HOMING:
                        self._go_idle()  # homing ends in idle by itself
                    else:
                        runner.restart()  # run mode starts its file again

    # --- programs in slots --------------------------------------------------------------------
    def _program(self, slot: Slot) -> Program | None:
        """What `slot` holds, parsed (the same object while the slot is unchanged); None where empty."""
        stored = self._slots.get(slot)
        if stored is None:
            return None
        cached = self._programs.get(slot)
        if cached is not None and cached[0] is stored.body:
            return cached[1]
        program = parse_program(stored.body.decode(conventions.WIRE_ENCODING_DEFAULT, errors="replace"))
        self._programs[slot] = (stored.body, program)
        return program

    def _run_file(self, index: int) -> Program | None:
        program = self._program(Slot.run(index))
        return program if program is not None and any(line.instructions for line in program.lines) else None

    def _leave_file_mode_if_done(self) -> None:
        if self._files.wants_idle:
            self._files.reset()
            self._mode = Mode.IDLE

    # --- soft reset ---------------------------------------------------------------------------
    def _soft_reset(self) -> None:
        """0x18 (with `_flagSoftRst=1`): the board restarts. Motion stops at once, a transfer under way is
        dropped (its slot intact), RAM comes from the parameter file and the position counters from the
        power-on angles `_rePosJ#`; only the flash (slots, parameters) is kept."""
        self.soft_resets += 1
        self.machine.power_on(self._flash_params)
        self._files.reset()
        self._line.clear()
        self._drop_lines()
        self._pause = None
        self._runner.load(None)
        self._teach_pending = False
        self._reset_move = None
        self._mode = Mode.IDLE
        self._store.save_position(self.machine.joints_deg)

    def save_state(self) -> None:
        """Keep the position where it stands now (also when the arm is moving: a process ends)."""
        with self.lock:
            self._store.save_position(self.machine.joints_deg)


class _FlashAccess:
    """The slots as file mode sees them."""

    def __init__(self, slots: dict[Slot, StoredFile], write: Callable[[Slot, bytes, bytes], None]) -> None:
        self._slots = slots
        self.write_file = write

    def read_body(self, slot: Slot) -> bytes:
        stored = self._slots.get(slot)
        return b"" if stored is None else stored.body
