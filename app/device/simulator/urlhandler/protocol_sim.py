"""`sim://` for pyserial: a serial port whose far end is the simulated controller."""

from __future__ import annotations

import numbers
import time

from serial.serialutil import PortNotOpenError, SerialBase, SerialException, to_bytes

from app.device.simulator.cable import SimCable
from app.device.simulator.controller import SimulatedController
from app.device.simulator.factory import Bench, make_bench
from app.device.simulator.options import OptionProblem, parse_url


class Serial(SerialBase):
    """Opened by `serial.serial_for_url("sim://?…")` once `register_url_scheme()` has run. The controller
    is built at the first open and kept over close/open, so a test can pull the cable, put it back and
    open the same port again."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        self._bench: Bench | None = None
        self._bench_url: str | None = None
        super().__init__(*args, **kwargs)

    # --- what tests reach for -----------------------------------------------------------------
    @property
    def controller(self) -> SimulatedController:
        return self._built().controller

    @property
    def cable(self) -> SimCable:
        return self._built().cable

    def _built(self) -> Bench:
        if self._bench is None:
            raise SerialException("the sim:// port has not been opened yet")
        return self._bench

    # --- opening ------------------------------------------------------------------------------
    def open(self) -> None:
        if self.is_open:
            raise SerialException("Port is already open.")
        if self._port is None:
            raise SerialException("Port must be configured before it can be used.")
        if self._bench is None or self._bench_url != self._port:
            options = parse_url(str(self._port))
            if isinstance(options, OptionProblem):
                raise SerialException(options.message)
            self._bench = make_bench(options)
            self._bench_url = str(self._port)
        self._bench.cable.open()
        if self._bench.ticker is not None:
            self._bench.ticker.start()
        self._reconfigure_port()
        self.is_open = True

    def close(self) -> None:
        if self._bench is not None and self.is_open:
            self._bench.cable.close()
            if self._bench.ticker is not None:
                self._bench.ticker.stop()
            self._bench.controller.save_state()
        self.is_open = False

    def _reconfigure_port(self) -> None:
        if not isinstance(self._baudrate, numbers.Integral) or not 0 < self._baudrate < 2**32:
            raise ValueError(f"invalid baudrate: {self._baudrate!r}")

    # --- data ---------------------------------------------------------------------------------
    def _cable(self) -> SimCable:
        if not self.is_open or self._bench is None:
            raise PortNotOpenError()
        return self._bench.cable

    @property
    def in_waiting(self) -> int:
        return self._cable().in_waiting

    @property
    def out_waiting(self) -> int:
        return self._cable().out_waiting

    def read(self, size: int = 1) -> bytes:
        return self._cable().read(size, self._timeout)

    def write(self, data: bytes | bytearray | memoryview) -> int:
        return self._cable().write(to_bytes(data), self._write_timeout)

    def flush(self) -> None:
        """Wait until the transmit buffer is on the line."""
        cable = self._cable()
        while cable.out_waiting:
            time.sleep(0.001)

    def reset_input_buffer(self) -> None:
        self._cable().reset_input_buffer()

    def reset_output_buffer(self) -> None:
        self._cable().reset_output_buffer()

    def cancel_read(self) -> None:
        if self._bench is not None:
            self._bench.cable.cancel_read()

    def cancel_write(self) -> None:
        if self._bench is not None:
            self._bench.cable.cancel_write()

    # --- modem lines: there are none, as on the controller's 3-wire port -----------------------
    def _update_break_state(self) -> None:
        pass

    def _update_rts_state(self) -> None:
        pass

    def _update_dtr_state(self) -> None:
        pass

    @property
    def cts(self) -> bool:
        self._cable()
        return True

    @property
    def dsr(self) -> bool:
        self._cable()
        return True

    @property
    def ri(self) -> bool:
        self._cable()
        return False

    @property
    def cd(self) -> bool:
        self._cable()
        return True
