"""VISA plumbing shared by the real-instrument drivers: one link per instrument, clear faults.

Every command a driver sends goes through `VisaLink`, which turns pyvisa's errors into an
`InstrumentError` naming the instrument, its VISA address and the command. No ROS here.
"""

from __future__ import annotations

from typing import Any


class InstrumentError(RuntimeError):
    """A real instrument failed or refused: `instrument` (kind and address), `command`, `reason`."""

    def __init__(self, instrument: str, command: str, reason: str) -> None:
        self.instrument, self.command, self.reason = instrument, command, reason
        super().__init__(f"{instrument}: {command}: {reason}" if command else f"{instrument}: {reason}")


def resource_manager(library: str = "") -> Any:
    """A pyvisa ResourceManager for `library` ("" : pyvisa's default; "FILE.yaml@sim" : pyvisa-sim)."""
    import pyvisa

    try:
        return pyvisa.ResourceManager(library) if library else pyvisa.ResourceManager()
    except (OSError, ValueError) as exc:
        raise InstrumentError(
            "VISA", "open library", f"cannot load VISA library {library or 'default'!r}: {exc}"
        ) from None


class VisaLink:
    """A message-based VISA session to one instrument (`name` says which, e.g. "function generator").

    `timeout` [s] bounds every read; newline terminates messages both ways (GPIB, USBTMC and
    VXI-11 instruments of the 33xxx / InfiniiVision families all accept it).
    """

    def __init__(self, name: str, address: str, manager: Any, timeout: float = 2.0) -> None:
        import pyvisa

        self.name, self.address, self.timeout = name, address, timeout
        self.label = f"{name} at {address}"
        try:
            self.resource = manager.open_resource(
                address, read_termination="\n", write_termination="\n", timeout=int(round(timeout * 1000))
            )
        except pyvisa.errors.VisaIOError as exc:
            if exc.error_code == pyvisa.constants.StatusCode.error_resource_not_found:
                raise InstrumentError(self.label, "open", "instrument not found (is it on and connected?)") from None
            raise InstrumentError(self.label, "open", self._describe(exc)) from None
        except ValueError as exc:  # pyvisa: a malformed resource name
            raise InstrumentError(self.label, "open", f"not a VISA resource name: {exc}") from None
        if not self.resource.session:
            # VI_NULL is never a valid session; pyvisa-sim returns it (without raising) for an unknown address.
            raise InstrumentError(self.label, "open", "instrument not found (is it on and connected?)")

    def _describe(self, exc: Exception) -> str:
        import pyvisa

        if isinstance(exc, pyvisa.errors.VisaIOError) and exc.error_code == pyvisa.constants.StatusCode.error_timeout:
            return f"no answer within {self.timeout:g} s (timeout)"
        return f"VISA error: {exc}"

    def write(self, command: str) -> None:
        import pyvisa

        try:
            self.resource.write(command)
        except pyvisa.errors.VisaIOError as exc:
            raise InstrumentError(self.label, command, self._describe(exc)) from None

    def query(self, command: str) -> str:
        import pyvisa

        try:
            return self.resource.query(command).strip()
        except pyvisa.errors.VisaIOError as exc:
            raise InstrumentError(self.label, command, self._describe(exc)) from None

    def send(self, command: str, error_query: str) -> None:
        """Write a setting, then read the error queue (`error_query`); a refusal names the command."""
        self.write(command)
        answer = self.query(error_query)
        if not answer.startswith("+0"):
            raise InstrumentError(self.label, command, f"the instrument refused it: {answer}")

    def query_block(self, command: str) -> bytes:
        """Send `command` and read its IEEE 488.2 definite-length block (#<n><length><bytes>) exactly."""
        import pyvisa

        self.write(command)
        try:
            head = bytes(self.resource.read_bytes(2))
            if head[:1] != b"#" or not head[1:2].isdigit() or head[1:2] == b"0":
                self._drain()
                raise InstrumentError(
                    self.label, command, f"corrupt block: starts with {head!r}, not #<digits> (IEEE 488.2 block)"
                )
            digits = bytes(self.resource.read_bytes(int(head[1:2])))
            if not digits.isdigit():
                self._drain()
                raise InstrumentError(self.label, command, f"corrupt block: length field {digits!r} is not a number")
            length = int(digits)
        except pyvisa.errors.VisaIOError as exc:
            raise InstrumentError(self.label, command, f"no block header: {self._describe(exc)}") from None
        try:
            data = bytes(self.resource.read_bytes(length, break_on_termchar=False)) if length else b""
        except pyvisa.errors.VisaIOError as exc:
            raise InstrumentError(
                self.label, command, f"short block: the header announces {length} bytes ({self._describe(exc)})"
            ) from None
        try:
            self.resource.read_bytes(1)  # the message terminator after the block
        except pyvisa.errors.VisaIOError:
            pass
        return data

    def _drain(self) -> None:
        """Read and drop what is left of a broken answer, so the next query starts clean."""
        import pyvisa

        try:
            self.resource.read_raw()
        except pyvisa.errors.VisaIOError:
            pass

    def close(self) -> None:
        try:
            self.resource.close()
        except Exception:  # noqa: BLE001 - closing a dead session must not hide the fault that killed it
            pass
