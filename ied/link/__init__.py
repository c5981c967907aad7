"""Where frames meet the outside: the Link protocol, the AF_PACKET raw link, the in-memory
hub tests and the in-memory fleet use, pcap/pcapng files, and network-namespace checks."""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "base": ("Link", "LinkError"),
    "raw": ("RawLink",),
    "memory": ("MemoryHub", "MemoryLink"),
    "pcap": ("CapturedPacket", "PcapError", "PcapReader", "PcapWriter", "read_pcap"),
    "netns": ("enter_netns", "is_root_netns"),
})
