"""VISA plumbing shared by the real-instrument drivers: one link per instrument, clear faults.

Every command a driver sends goes through `VisaLink`, which turns pyvisa's errors into an
`InstrumentError` naming the instrument, its VISA address and the command. No ROS here.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any


class InstrumentError(RuntimeError):
    """A real instrument failed or refused: `instrument` (kind and address), `command`, `reason`."""

    def __init__(self, instrument: str, command: str, reason: str) -> None:
        self.instrument, self.command, self.reason = instrument, command, reason
        super().__init__(f"{instrument}: {command}: {reason}" if command else f"{instrument}: {reason}")


#: What lab.yaml's visa_library may be, in words.
LIBRARY_ALLOWED = ('"" (the default VISA), @py (pyvisa-py), @ivi, a VISA library file, a bare library name the '
                   "system's loader finds (libvisa.so.7, or visa), or FILE.yaml@sim (pyvisa-sim)")  # fmt: skip


#: Every VISA library exports these (VISA 5 / IVI-3.2); a shared object without them is not one.
VISA_SYMBOLS = (b"viOpenDefaultRM", b"viOpen", b"viRead", b"viWrite")
#: The headers of a shared library: ELF (Linux), Mach-O (macOS, 64-bit and universal), PE (Windows).
_LIBRARY_MAGIC = (b"\x7fELF", b"\xcf\xfa\xed\xfe", b"\xca\xfe\xba\xbe", b"MZ")
#: The folders the system's loader searches last (ld.so(8): its default path, Debian's multiarch folders).
SYSTEM_LIBRARY_FOLDERS = ("/lib", "/usr/lib", "/lib64", "/usr/lib64", "/usr/local/lib", "/lib/x86_64-linux-gnu",
                          "/usr/lib/x86_64-linux-gnu", "/lib/aarch64-linux-gnu",
                          "/usr/lib/aarch64-linux-gnu")  # fmt: skip


def check_library(library: str, folder: str | None = None) -> str:
    """Refuse (LabError, before any instrument is opened) a visa_library that is not what it says it is; return the
    library to hand pyvisa.

    A pyvisa-sim file (`FILE.yaml@sim`) must be a regular .yaml file; a library path must be a
    regular file that is a shared library (its header) exporting the VISA functions (their names
    in its symbol table), checked by reading it, never by loading it (loading runs its code). A
    relative path starts at `folder` (lab.yaml's). A bare library name (``libvisa.so.7``, or a
    short one such as ``visa``) is looked up where the system's loader would find it
    (`find_library_file`) and checked the same way; what is returned for it is the file found, so
    that the library loaded is the one checked. Everything else is returned as given.
    """
    from ..base.errors import LabError
    from ..base.paths import resolve_in_file

    if library in ("", "@py", "@ivi", "@sim"):
        return library
    base = folder or "."
    if library.endswith("@sim"):
        resolve_in_file(library[: -len("@sim")], base, "visa_library", "a pyvisa-sim definitions file (FILE.yaml@sim)",
                        LabError, suffixes=(".yaml", ".yml"))  # fmt: skip
        return library
    if "@" in library:
        raise LabError("visa_library", library, f"has an unknown backend; must be {LIBRARY_ALLOWED}")
    if "/" not in library and "\\" not in library:  # a bare name: where the system's loader finds it
        if not _BARE_NAME.fullmatch(library):
            raise LabError("visa_library", library, f"is not a library name; must be {LIBRARY_ALLOWED}")
        found = find_library_file(library)
        if found is None:
            raise LabError("visa_library", library, "no shared library of that name where the system's loader "
                           "looks (LD_LIBRARY_PATH, ldconfig's cache, /lib, /usr/lib, ...); give its path")  # fmt: skip
        if not _is_visa_library(found):
            raise LabError("visa_library", library, f"{found} (where the loader finds it) is not a VISA library (a "
                           "shared library exporting viOpenDefaultRM); it was not loaded")  # fmt: skip
        return str(found)
    path = resolve_in_file(library, base, "visa_library", "a VISA library file", LabError)
    if not _is_visa_library(path):
        raise LabError("visa_library", library, f"{path} is not a VISA library (a shared library exporting "
                       "viOpenDefaultRM); it was not loaded")  # fmt: skip
    return library


#: A bare library name: letters, digits and . _ + - (no path, no spaces).
_BARE_NAME = re.compile(r"[A-Za-z0-9_+-][A-Za-z0-9_.+-]*")


def find_library_file(name: str) -> Path | None:
    """The regular file the system's loader would open for the bare library name `name`, found without loading
    anything: in the folders of LD_LIBRARY_PATH, then ldconfig's cache (`ldconfig -p`), then the system folders
    (`SYSTEM_LIBRARY_FOLDERS`); a short name (``visa``) is first made a file name by ctypes.util.find_library.
    None when there is none."""
    import ctypes.util
    import os

    names = [name]
    if ".so" not in name and not name.endswith((".dylib", ".dll")):
        short = ctypes.util.find_library(name)  # a short name: libNAME.so.N from ldconfig's cache (or gcc, ld)
        names = [short] if short else []
    for candidate in names:
        folders = [f for f in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if f]
        for folder in folders:
            if (Path(folder) / candidate).is_file():
                return (Path(folder) / candidate).resolve()
        cached = _ldconfig_cache().get(candidate)
        if cached is not None and Path(cached).is_file():
            return Path(cached).resolve()
        for folder in SYSTEM_LIBRARY_FOLDERS:
            if (Path(folder) / candidate).is_file():
                return (Path(folder) / candidate).resolve()
    return None


def _ldconfig_cache() -> dict[str, str]:
    """ldconfig's cache of library names and their files (`ldconfig -p`), {} where there is no ldconfig."""
    import shutil
    import subprocess

    program = shutil.which("ldconfig") or next((p for p in ("/sbin/ldconfig", "/usr/sbin/ldconfig")
                                                if Path(p).is_file()), None)  # fmt: skip
    if program is None:
        return {}
    try:
        listing = subprocess.run([program, "-p"], capture_output=True, text=True, timeout=10, check=False).stdout
    except (OSError, subprocess.SubprocessError):
        return {}
    cache: dict[str, str] = {}
    for line in listing.splitlines():
        soname, arrow, path = line.strip().partition(" => ")
        if arrow:
            cache.setdefault(soname.split(" (", 1)[0], path.strip())
    return cache


def _is_visa_library(path: object) -> bool:
    """Whether the file at `path` is a shared library that names the VISA functions (read, not loaded)."""
    import mmap

    try:
        with open(path, "rb") as f:  # type: ignore[arg-type]
            if not any(f.read(4).startswith(m) for m in _LIBRARY_MAGIC):
                return False
            f.seek(0, 2)
            if f.tell() == 0:
                return False
            with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as data:
                return all(data.find(name + b"\x00") >= 0 for name in VISA_SYMBOLS)
    except (OSError, ValueError):
        return False


def _reason(exc: BaseException) -> str:
    """An error's text on one line: pyvisa-sim puts a whole traceback into its message; keep its head and last line."""
    text = str(exc).replace("\\n", "\n")
    head, traceback, rest = text.partition("Traceback (most recent call last)")
    lines = [line.strip(" '\"") for line in rest.splitlines() if line.strip(" '\"")]
    head = " ".join(head.split()).strip(" '\"").rstrip(".")
    if traceback and lines:
        return f"{head}: {lines[-1]}" if head else lines[-1]
    return " ".join(text.split()) or type(exc).__name__


def resource_manager(library: str = "") -> Any:
    """A pyvisa ResourceManager for `library`.

    "" : pyvisa's default, a vendor (IVI) VISA when one is installed, else pyvisa-py; "@py" :
    pyvisa-py (pure Python, pinned: TCPIP, USB through PyUSB and libusb-package, serial through
    pyserial); "@ivi" or a library path: a vendor VISA (NI-VISA, Keysight IO Libraries);
    "FILE.yaml@sim" : pyvisa-sim.
    """
    import pyvisa

    try:
        return pyvisa.ResourceManager(library) if library else pyvisa.ResourceManager()
    except Exception as exc:  # noqa: BLE001 - a library that loads but fails in pyvisa's hands: one line, whatever it raised
        raise InstrumentError(
            "VISA", "open library", f"cannot load VISA library {library or 'default'!r}: {_reason(exc)}"
        ) from None


def backend_label(manager: Any) -> str:
    """Which VISA implementation `manager` runs on, in words: "pyvisa-py 0.8.1", "IVI VISA /path/libvisa.so"."""
    library = manager.visalib
    package = type(library).__module__.split(".")[0]
    if package == "pyvisa_py":
        from pyvisa_py import __version__

        return f"pyvisa-py {__version__}"
    if package == "pyvisa_sim":
        from importlib.metadata import version

        return f"pyvisa-sim {version('pyvisa-sim')}"
    return f"IVI VISA {library.library_path}"


def visa_backend(library: str = "") -> str:
    """The backend `library` resolves to (`backend_label`), or "no VISA backend (why)"."""
    try:
        return backend_label(resource_manager(library))
    except InstrumentError as exc:
        return f"no VISA backend ({exc.reason})"


def missing_piece(manager: Any, address: str) -> str:
    """What the backend lacks to reach `address` ("" : nothing known to be missing).

    pyvisa-py reaches TCPIP instruments by itself, USB ones through PyUSB and a libusb (both
    pinned), serial ones through pyserial; GPIB only through linux-gpib's Python bindings or
    gpib-ctypes (with linux-gpib's library and kernel driver), which no package registry here
    carries. A vendor VISA brings its own drivers.
    """
    if type(manager.visalib).__module__.split(".")[0] != "pyvisa_py":
        return ""
    from pyvisa import constants
    from pyvisa.rname import parse_resource_name

    try:
        parsed = parse_resource_name(address)
    except ValueError:
        return ""  # a malformed name: opening it says so
    kind = parsed.interface_type_const
    if kind == constants.InterfaceType.gpib:
        try:  # pyvisa-py's GPIB module raises ImportError without a GPIB library behind it
            import pyvisa_py.gpib  # noqa: F401
        except ImportError:
            return "needs linux-gpib or gpib-ctypes (pyvisa-py has no GPIB driver of its own), or a vendor VISA"
    if kind == constants.InterfaceType.usb and _libusb() is None:
        return "needs libusb (libusb-package, or the system's libusb-1.0) for PyUSB"
    if kind == constants.InterfaceType.asrl:
        try:
            import serial  # noqa: F401
        except ImportError:
            return "needs pyserial"
    return ""


def _libusb() -> Any:
    """A PyUSB libusb-1.0 backend: libusb-package's, else the system's; None when there is none."""
    try:
        import libusb_package

        backend = libusb_package.get_libusb1_backend()
        if backend is not None:
            return backend
    except ImportError:
        pass
    try:
        import usb.backend.libusb1

        return usb.backend.libusb1.get_backend()
    except ImportError:
        return None


def _link_errors() -> tuple[type[BaseException], ...]:
    """What a VISA call raises when the instrument or the link fails: pyvisa's VisaIOError, and OSError from
    pyvisa-py's own sockets (a TCPIP instrument that refuses or drops the connection)."""
    import pyvisa

    return (pyvisa.errors.VisaIOError, OSError)


class VisaLink:
    """A message-based VISA session to one instrument (`name` says which, e.g. "function generator").

    `timeout` [s] bounds every read; newline terminates messages both ways (GPIB, USBTMC and
    VXI-11 instruments of the 33xxx / InfiniiVision families all accept it).
    """

    def __init__(self, name: str, address: str, manager: Any, timeout: float = 2.0) -> None:
        import pyvisa

        self.name, self.address, self.timeout = name, address, timeout
        self.label = f"{name} at {address}"
        self.backend = backend_label(manager)
        missing = missing_piece(manager, address)
        if missing:
            raise InstrumentError(self.label, "open", missing)
        try:
            self.resource = manager.open_resource(
                address, read_termination="\n", write_termination="\n", timeout=int(round(timeout * 1000))
            )
        except _link_errors() as exc:
            if getattr(exc, "error_code", None) == pyvisa.constants.StatusCode.error_resource_not_found:
                raise InstrumentError(self.label, "open", "instrument not found (is it on and connected?)") from None
            raise InstrumentError(self.label, "open", self._describe(exc)) from None
        except ValueError as exc:  # pyvisa: a malformed resource name; pyvisa-py: also a device it cannot reach
            from pyvisa.rname import parse_resource_name

            try:
                parse_resource_name(address)
            except ValueError:
                raise InstrumentError(self.label, "open", f"not a VISA resource name: {exc}") from None
            if "No device found" in str(exc):
                raise InstrumentError(self.label, "open", "instrument not found (is it on and connected?)") from None
            raise InstrumentError(self.label, "open", f"{str(exc).splitlines()[0]} ({self.backend})") from None
        if not self.resource.session:
            # VI_NULL is never a valid session; pyvisa-sim returns it (without raising) for an unknown address.
            raise InstrumentError(self.label, "open", "instrument not found (is it on and connected?)")

    def _describe(self, exc: Exception) -> str:
        import pyvisa

        if isinstance(exc, pyvisa.errors.VisaIOError) and exc.error_code == pyvisa.constants.StatusCode.error_timeout:
            return f"no answer within {self.timeout:g} s (timeout)"
        if isinstance(exc, OSError):  # pyvisa-py's sockets: refused, reset, unreachable
            return f"connection failed: {exc.strerror or exc}"
        return f"VISA error: {exc}"

    def write(self, command: str) -> None:

        try:
            self.resource.write(command)
        except _link_errors() as exc:
            raise InstrumentError(self.label, command, self._describe(exc)) from None

    def query(self, command: str) -> str:

        try:
            return self.resource.query(command).strip()
        except _link_errors() as exc:
            raise InstrumentError(self.label, command, self._describe(exc)) from None

    def send(self, command: str, error_query: str) -> None:
        """Write a setting, then read the error queue (`error_query`); a refusal names the command."""
        self.write(command)
        answer = self.query(error_query)
        if not answer.startswith("+0"):
            raise InstrumentError(self.label, command, f"the instrument refused it: {answer}")

    def query_block(self, command: str) -> bytes:
        """Send `command` and read its IEEE 488.2 definite-length block (#<n><length><bytes>) exactly."""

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
        except _link_errors() as exc:
            raise InstrumentError(self.label, command, f"no block header: {self._describe(exc)}") from None
        try:
            data = bytes(self.resource.read_bytes(length, break_on_termchar=False)) if length else b""
        except _link_errors() as exc:
            raise InstrumentError(
                self.label, command, f"short block: the header announces {length} bytes ({self._describe(exc)})"
            ) from None
        try:
            self.resource.read_bytes(1)  # the message terminator after the block
        except _link_errors():
            pass
        return data

    def _drain(self) -> None:
        """Read and drop what is left of a broken answer, so the next query starts clean."""

        try:
            self.resource.read_raw()
        except _link_errors():
            pass

    def close(self) -> None:
        try:
            self.resource.close()
        except Exception:  # noqa: BLE001 - closing a dead session must not hide the fault that killed it
            pass
