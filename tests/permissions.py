"""Tests of file permissions when the tests run as root (which ignores them): a command prefix that drops
the capabilities that let root bypass permissions."""
import os
import shutil

import pytest


def drop_dac_override():
    """Command prefix that makes root subject to file permissions (setpriv without CAP_DAC_OVERRIDE), or []."""
    if os.geteuid() != 0:
        return []
    exe = shutil.which("setpriv")
    if exe is None:
        pytest.skip("running as root without setpriv: permissions cannot be tested")
    return [exe, "--bounding-set=-dac_override,-dac_read_search"]
