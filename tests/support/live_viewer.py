"""A Foxglove WebSocket viewer written from the published protocol (foxglove/ws-protocol,
docs/spec.md), independently of the planner's server, for tests/all/live_view.rs.

    live_viewer.py ws://HOST:PORT OUT.json [--subscribe-after-first-message]

Connects offering the subprotocols foxglove.sdk.v1 and foxglove.websocket.v1, expects
serverInfo then advertise, subscribes to every advertised channel, decodes each binary
message-data frame (opcode 0x01, uint32 subscription id, uint64 timestamp, little-endian, then
the JSON payload) and writes what it saw when the server closes the connection:
{"subprotocol", "server_info", "channels": [...], "messages": [[topic, time_ns, payload], ...]}.
"""

import asyncio
import json
import struct
import sys

import websockets


async def view(uri, out):
    async with websockets.connect(
        uri, subprotocols=["foxglove.sdk.v1", "foxglove.websocket.v1"], max_size=None
    ) as ws:
        info = json.loads(await ws.recv())
        assert info["op"] == "serverInfo", info
        advertise = json.loads(await ws.recv())
        assert advertise["op"] == "advertise", advertise
        channels = advertise["channels"]
        # Subscription ids of our own choosing, distinct from the channel ids on purpose.
        by_subscription = {100 + i: c for i, c in enumerate(channels)}
        await ws.send(json.dumps({
            "op": "subscribe",
            "subscriptions": [{"id": s, "channelId": c["id"]} for s, c in by_subscription.items()],
        }))
        messages, statuses = [], []
        async for frame in ws:
            if isinstance(frame, str):
                statuses.append(json.loads(frame))
                continue
            opcode = frame[0]
            assert opcode == 0x01, f"opcode {opcode}"
            subscription, time_ns = struct.unpack_from("<IQ", frame, 1)
            channel = by_subscription[subscription]
            messages.append([channel["topic"], time_ns, json.loads(frame[13:])])
        result = {
            "subprotocol": ws.subprotocol,
            "server_info": info,
            "channels": channels,
            "statuses": statuses,
            "messages": messages,
        }
    with open(out, "w") as f:
        json.dump(result, f)


if __name__ == "__main__":
    asyncio.run(view(sys.argv[1], sys.argv[2]))
