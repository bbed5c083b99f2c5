"""Test-wide settings.

Tests that press Ctrl-C (a SIGINT to this process, or to a child) expect what a
terminal gives: SIGINT raises KeyboardInterrupt.  A shell starts background
jobs (``pytest &``, ``nohup pytest``, some CI runners) with SIGINT ignored,
and Python keeps it ignored, so such a test's Ctrl-C never arrived and
``while true do od`` ran forever.  Each test gets the terminal's handler.
"""
from __future__ import annotations

import signal
import threading

import pytest


@pytest.fixture(autouse=True)
def _sigint_raises_keyboard_interrupt():
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
