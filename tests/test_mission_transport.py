"""UDP endpoints on loopback: reliable messages arrive exactly once whatever the faults; faults do what they say."""

import asyncio

import pytest

from coroute.mission.clock import MissionClock
from coroute.mission.transport import Endpoint, Faults, is_loopback

TIMEOUT_S = 20.0


def run(coro):
    return asyncio.run(asyncio.wait_for(coro, TIMEOUT_S))


async def pair(faults_a=None, faults_b=None, scale=100.0):
    clock = MissionClock(scale)
    clock.start()
    a = Endpoint("manager", "m", clock=clock, faults=faults_a, retry_s=0.5)
    b = Endpoint("uav", "m", clock=clock, faults=faults_b, retry_s=0.5)
    await a.open("127.0.0.1", 0)
    await b.open("127.0.0.1", 0)
    return a, b


async def receive(endpoint, n, *, kind=None):
    got = []
    while len(got) < n:
        message, _ = await endpoint.inbox.get()
        if kind is None or message["kind"] == kind:
            got.append(message)
    return got


def end(outcome):
    return {"outcome": outcome}


def test_reliable_messages_arrive_once_each_through_heavy_loss_duplication_and_reordering():
    async def main():
        f = Faults(loss=0.4, duplicate=0.3, reorder=0.3, delay_s=0.2, reorder_s=0.5, seed=3)
        a, b = await pair(f, Faults(loss=0.4, duplicate=0.3, seed=4))
        try:
            for k in range(40):
                a.send("end", end(f"m{k}"), b.address)
            got = await receive(b, 40)
            while a.unacknowledged:  # the acknowledgements get through too, in the end
                await asyncio.sleep(0.01)
            await asyncio.sleep(0.1)  # late copies still in flight are recognised and dropped
            assert b.inbox.empty()
            assert sorted(m["outcome"] for m in got) == sorted(f"m{k}" for k in range(40))
            assert a.stats.dropped > 0 and a.stats.duplicated > 0 and a.stats.reordered > 0
            assert a.stats.retransmitted > 0 and b.stats.duplicates_ignored > 0
        finally:
            a.close()
            b.close()

    run(main())


def test_unreliable_messages_are_sent_once_and_may_be_lost():
    async def main():
        a, b = await pair(Faults(loss=0.5, seed=1))
        try:
            for k in range(200):
                a.send("ack", {"of": k + 1, "of_boot": "x"}, b.address)
            await asyncio.sleep(0.2)
            assert a.unacknowledged == 0 and a.stats.retransmitted == 0
            assert b.inbox.qsize() == 0  # acks are consumed by the endpoint, never delivered
            assert 50 < a.stats.dropped < 150
        finally:
            a.close()
            b.close()

    run(main())


def test_reordering_lets_later_datagrams_overtake():
    async def main():
        a, b = await pair(Faults(reorder=0.5, reorder_s=2.0, seed=7))
        try:
            for k in range(30):
                a.send("telemetry", {"vehicle": "uav", "tseq": k, "t": 0.0, "x": 0.0, "y": 0.0, "energy_j": None,
                                     "ins_id": None, "completed": 0, "ready": None, "airborne": None, "version": 0,
                                     "phase": "idle"}, b.address)
            got = [m["tseq"] for m in await receive(b, 30)]
            assert sorted(got) == list(range(30)) and got != list(range(30))
        finally:
            a.close()
            b.close()

    run(main())


def test_a_delay_is_in_mission_seconds():
    async def main():
        a, b = await pair(Faults(delay_s=10.0), scale=100.0)  # 10 mission s = 0.1 wall s
        try:
            loop = asyncio.get_running_loop()
            t0 = loop.time()
            a.send("end", end("x"), b.address)
            await receive(b, 1)
            assert 0.09 <= loop.time() - t0 < 2.0
        finally:
            a.close()
            b.close()

    run(main())


def test_a_newer_message_with_the_same_key_supersedes_the_unacknowledged_one():
    async def main():
        a, b = await pair()
        b.close()  # nobody acknowledges
        try:
            a.send("end", end("old"), ("127.0.0.1", b.address[1]), key="plan:uav")
            a.send("end", end("new"), ("127.0.0.1", b.address[1]), key="plan:uav")
            assert a.unacknowledged == 1
            assert [p.key for p in a._pending.values()] == ["plan:uav"]
        finally:
            a.close()

    run(main())


def test_hellos_are_retransmitted_before_the_mission_clock_starts():
    async def main():
        clock = MissionClock(50.0)  # not started: mission time stands at 0
        agent = Endpoint("uav", None, clock=clock, faults=Faults(loss=0.7, seed=2))
        manager = Endpoint("manager", "m", clock=MissionClock(50.0))
        await agent.open()
        await manager.open()
        try:
            agent.send("hello", {"vehicle": "uav", "version": -1, "completed": 0}, manager.address)
            (hello,) = await receive(manager, 1)
            assert hello["mission"] == ""  # an agent that does not know the mission yet
        finally:
            agent.close()
            manager.close()

    run(main())


def test_datagrams_of_another_mission_or_not_of_the_protocol_are_ignored():
    async def main():
        a, b = await pair()
        other = Endpoint("ugv", "another", clock=MissionClock(10.0))
        await other.open()
        try:
            other.send("end", end("x"), b.address)
            a._write(b"not json", b.address)
            a.send("end", end("mine"), b.address)
            (got,) = await receive(b, 1)
            assert got["outcome"] == "mine"
            await asyncio.sleep(0.05)
            # The other mission's message is never acknowledged, so its sender may retransmit it
            # (every ~0.05 s wall at 10x) before the check: each copy is ignored, none delivered.
            assert b.stats.foreign >= 1 and b.stats.malformed == 1 and b.stats.received == 1
        finally:
            a.close()
            b.close()
            other.close()

    run(main())


@pytest.mark.parametrize("kwargs, match", [
    ({"loss": 1.0}, "faults.loss: 1 would drop every datagram"),
    ({"duplicate": -0.1}, r"faults.duplicate: must be a probability in \[0, 1\]"),
    ({"delay_s": float("inf")}, "faults.delay_s: must be a finite number >= 0"),
])
def test_bad_faults_are_named(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Faults(**kwargs)


def test_loopback_addresses():
    assert all(is_loopback(h) for h in ("127.0.0.1", "127.3.2.1", "::1", "localhost"))
    assert not any(is_loopback(h) for h in ("0.0.0.0", "192.168.1.2", "10.0.0.1", "example.org", "::"))


def test_the_clock_scales_and_sleeps_in_mission_seconds():
    async def main():
        clock = MissionClock(200.0)
        assert clock.now() == 0.0 and not clock.started
        clock.start(lead_s=2.0)  # mission time 0 comes 2 mission s (10 ms) from now
        assert -2.5 < clock.now() < 0.0
        await clock.sleep_until(4.0)
        assert clock.now() >= 4.0
        assert clock.wall_s(100.0) == 0.5

    run(main())
    with pytest.raises(ValueError, match="time scale must be a positive number"):
        MissionClock(0.0)
