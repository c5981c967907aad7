<?xml version='1.0' encoding='UTF-8'?>
<SCL xmlns="http://www.iec.ch/61850/2003/SCL" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" version="2007" revision="B" release="4">
	<Header id="solar-dc-microgrid-14bus" toolID="ied scl generate" nameStructure="IEDName"/>
	<Communication>
		<SubNetwork name="PROCESS_BUS" desc="process bus: GOOSE and Sampled Values" type="8-MMS">
			<BitRate unit="b/s" multiplier="M">100.0</BitRate>
			<ConnectedAP iedName="R12" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-01</P>
						<P type="APPID" xsi:type="tP_APPID">1001</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R21" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-02</P>
						<P type="APPID" xsi:type="tP_APPID">1002</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R15" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-03</P>
						<P type="APPID" xsi:type="tP_APPID">1003</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R51" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-04</P>
						<P type="APPID" xsi:type="tP_APPID">1004</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R23" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-05</P>
						<P type="APPID" xsi:type="tP_APPID">1005</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R32" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-06</P>
						<P type="APPID" xsi:type="tP_APPID">1006</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R24" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-07</P>
						<P type="APPID" xsi:type="tP_APPID">1007</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R42" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-08</P>
						<P type="APPID" xsi:type="tP_APPID">1008</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R25" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-09</P>
						<P type="APPID" xsi:type="tP_APPID">1009</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R52" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0A</P>
						<P type="APPID" xsi:type="tP_APPID">100A</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R34" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0B</P>
						<P type="APPID" xsi:type="tP_APPID">100B</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R43" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0C</P>
						<P type="APPID" xsi:type="tP_APPID">100C</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R45" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0D</P>
						<P type="APPID" xsi:type="tP_APPID">100D</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R54" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0E</P>
						<P type="APPID" xsi:type="tP_APPID">100E</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R47" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-0F</P>
						<P type="APPID" xsi:type="tP_APPID">100F</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R74" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-10</P>
						<P type="APPID" xsi:type="tP_APPID">1010</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R49" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-11</P>
						<P type="APPID" xsi:type="tP_APPID">1011</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R94" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-12</P>
						<P type="APPID" xsi:type="tP_APPID">1012</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R56" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-13</P>
						<P type="APPID" xsi:type="tP_APPID">1013</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R65" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-14</P>
						<P type="APPID" xsi:type="tP_APPID">1014</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R611" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-15</P>
						<P type="APPID" xsi:type="tP_APPID">1015</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R116" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-16</P>
						<P type="APPID" xsi:type="tP_APPID">1016</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R612" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-17</P>
						<P type="APPID" xsi:type="tP_APPID">1017</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R126" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-18</P>
						<P type="APPID" xsi:type="tP_APPID">1018</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R613" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-19</P>
						<P type="APPID" xsi:type="tP_APPID">1019</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R136" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1A</P>
						<P type="APPID" xsi:type="tP_APPID">101A</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R78" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1B</P>
						<P type="APPID" xsi:type="tP_APPID">101B</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R87" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1C</P>
						<P type="APPID" xsi:type="tP_APPID">101C</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R79" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1D</P>
						<P type="APPID" xsi:type="tP_APPID">101D</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R97" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1E</P>
						<P type="APPID" xsi:type="tP_APPID">101E</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R910" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-1F</P>
						<P type="APPID" xsi:type="tP_APPID">101F</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R109" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-20</P>
						<P type="APPID" xsi:type="tP_APPID">1020</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R914" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-21</P>
						<P type="APPID" xsi:type="tP_APPID">1021</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R149" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-22</P>
						<P type="APPID" xsi:type="tP_APPID">1022</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1011" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-23</P>
						<P type="APPID" xsi:type="tP_APPID">1023</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1110" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-24</P>
						<P type="APPID" xsi:type="tP_APPID">1024</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1213" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-25</P>
						<P type="APPID" xsi:type="tP_APPID">1025</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1312" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-26</P>
						<P type="APPID" xsi:type="tP_APPID">1026</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1314" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-27</P>
						<P type="APPID" xsi:type="tP_APPID">1027</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="R1413" apName="AP1">
				<GSE ldInst="PROT" cbName="gcbStatus">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-00-28</P>
						<P type="APPID" xsi:type="tP_APPID">1028</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="GRID" apName="AP1">
				<GSE ldInst="STATE" cbName="gcbGrid">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-01-01-00</P>
						<P type="APPID" xsi:type="tP_APPID">0100</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">00A</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
					<MinTime unit="s" multiplier="m">2</MinTime>
					<MaxTime unit="s" multiplier="m">1000</MaxTime>
				</GSE>
			</ConnectedAP>
			<ConnectedAP iedName="MU1" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-01</P>
						<P type="APPID" xsi:type="tP_APPID">4001</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU2" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-02</P>
						<P type="APPID" xsi:type="tP_APPID">4002</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU3" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-03</P>
						<P type="APPID" xsi:type="tP_APPID">4003</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU4" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-04</P>
						<P type="APPID" xsi:type="tP_APPID">4004</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU5" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-05</P>
						<P type="APPID" xsi:type="tP_APPID">4005</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU6" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-06</P>
						<P type="APPID" xsi:type="tP_APPID">4006</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU7" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-07</P>
						<P type="APPID" xsi:type="tP_APPID">4007</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU8" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-08</P>
						<P type="APPID" xsi:type="tP_APPID">4008</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU9" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-09</P>
						<P type="APPID" xsi:type="tP_APPID">4009</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU10" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-0A</P>
						<P type="APPID" xsi:type="tP_APPID">400A</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU11" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-0B</P>
						<P type="APPID" xsi:type="tP_APPID">400B</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU12" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-0C</P>
						<P type="APPID" xsi:type="tP_APPID">400C</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU13" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-0D</P>
						<P type="APPID" xsi:type="tP_APPID">400D</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
			<ConnectedAP iedName="MU14" apName="AP1">
				<SMV ldInst="MU" cbName="smvMeas">
					<Address>
						<P type="MAC-Address" xsi:type="tP_MAC-Address">01-0C-CD-04-00-0E</P>
						<P type="APPID" xsi:type="tP_APPID">400E</P>
						<P type="VLAN-ID" xsi:type="tP_VLAN-ID">014</P>
						<P type="VLAN-PRIORITY" xsi:type="tP_VLAN-PRIORITY">4</P>
					</Address>
				</SMV>
			</ConnectedAP>
		</SubNetwork>
	</Communication>
	<IED name="R12" desc="overcurrent relay at B1 on L12, looking towards B2" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R12PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B2" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">843.81</Val>
									<Val sGroup="2">952.14</Val>
									<Val sGroup="3">821.78</Val>
									<Val sGroup="4">74.65</Val>
									<Val sGroup="5">52.27</Val>
									<Val sGroup="6">67.65</Val>
									<Val sGroup="7">255.61</Val>
									<Val sGroup="8">966.39</Val>
									<Val sGroup="9">1100.27</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R21 pickup (opposite adjacent)" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R23 pickup (downstream same)" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream same)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream same)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R32 pickup (downstream opposite)" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream opposite)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream opposite)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU1" iedName="MU1" ldInst="MU" prefix="R12" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU1" iedName="MU1" ldInst="MU" prefix="R12" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R21" desc="overcurrent relay at B2 on L12, looking towards B1" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R21PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B1" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">286.45</Val>
									<Val sGroup="2">226.45</Val>
									<Val sGroup="3">196.45</Val>
									<Val sGroup="4">166.45</Val>
									<Val sGroup="5">136.45</Val>
									<Val sGroup="6">106.45</Val>
									<Val sGroup="7">76.45</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R12 pickup (opposite adjacent)" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R15 pickup (downstream same)" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R51 pickup (downstream opposite)" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU2" iedName="MU2" ldInst="MU" prefix="R21" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU2" iedName="MU2" ldInst="MU" prefix="R21" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R15" desc="overcurrent relay at B1 on L15, looking towards B5" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R15PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B5" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">1019.15</Val>
									<Val sGroup="2">964.77</Val>
									<Val sGroup="3">850.37</Val>
									<Val sGroup="4">106.7</Val>
									<Val sGroup="5">66.9</Val>
									<Val sGroup="6">77.7</Val>
									<Val sGroup="7">87.57</Val>
									<Val sGroup="8">232.2</Val>
									<Val sGroup="9">1095.82</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R51 pickup (opposite adjacent)" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream same)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream same)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream same)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream opposite)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream opposite)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream opposite)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU1" iedName="MU1" ldInst="MU" prefix="R15" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU1" iedName="MU1" ldInst="MU" prefix="R15" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R51" desc="overcurrent relay at B5 on L15, looking towards B1" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R51PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B1" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">312.79</Val>
									<Val sGroup="2">280.29</Val>
									<Val sGroup="3">247.79</Val>
									<Val sGroup="4">215.29</Val>
									<Val sGroup="5">182.79</Val>
									<Val sGroup="6">150.29</Val>
									<Val sGroup="7">117.79</Val>
									<Val sGroup="8">85.29</Val>
									<Val sGroup="9">52.79</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R15 pickup (opposite adjacent)" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R12 pickup (downstream same)" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R21 pickup (downstream opposite)" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU5" iedName="MU5" ldInst="MU" prefix="R51" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU5" iedName="MU5" ldInst="MU" prefix="R51" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R23" desc="overcurrent relay at B2 on L23, looking towards B3" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R23PROT/gcbStatus"/>
						<SettingControl numOfSGs="8" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B3" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">617.57</Val>
									<Val sGroup="2">326.11</Val>
									<Val sGroup="3">571.62</Val>
									<Val sGroup="4">426.55</Val>
									<Val sGroup="5">344.77</Val>
									<Val sGroup="6">166.11</Val>
									<Val sGroup="7">183.1</Val>
									<Val sGroup="8">129.16</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R32 pickup (opposite adjacent)" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R34 pickup (downstream same)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R43 pickup (downstream opposite)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU2" iedName="MU2" ldInst="MU" prefix="R23" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU2" iedName="MU2" ldInst="MU" prefix="R23" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R32" desc="overcurrent relay at B3 on L23, looking towards B2" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R32PROT/gcbStatus"/>
						<SettingControl numOfSGs="8" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B2" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">324.67</Val>
									<Val sGroup="2">189.07</Val>
									<Val sGroup="3">208.72</Val>
									<Val sGroup="4">120.75</Val>
									<Val sGroup="5">100.75</Val>
									<Val sGroup="6">60.75</Val>
									<Val sGroup="7">50</Val>
									<Val sGroup="8">123.19</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R23 pickup (opposite adjacent)" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R21 pickup (downstream same)" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream same)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream same)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R12 pickup (downstream opposite)" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream opposite)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream opposite)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU3" iedName="MU3" ldInst="MU" prefix="R32" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU3" iedName="MU3" ldInst="MU" prefix="R32" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R24" desc="overcurrent relay at B2 on L24, looking towards B4" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R24PROT/gcbStatus"/>
						<SettingControl numOfSGs="12" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B4" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">403.68</Val>
									<Val sGroup="2">430.04</Val>
									<Val sGroup="3">461.18</Val>
									<Val sGroup="4">401.26</Val>
									<Val sGroup="5">219.87</Val>
									<Val sGroup="6">183</Val>
									<Val sGroup="7">189.59</Val>
									<Val sGroup="8">237.97</Val>
									<Val sGroup="9">506.96</Val>
									<Val sGroup="10">530</Val>
									<Val sGroup="11">545.85</Val>
									<Val sGroup="12">594.19</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R42 pickup (opposite adjacent)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R43 pickup (downstream same)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream same)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream same)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream same)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R34 pickup (downstream opposite)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream opposite)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream opposite)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream opposite)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU2" iedName="MU2" ldInst="MU" prefix="R24" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU2" iedName="MU2" ldInst="MU" prefix="R24" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R42" desc="overcurrent relay at B4 on L24, looking towards B2" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R42PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B2" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">264.93</Val>
									<Val sGroup="2">209.93</Val>
									<Val sGroup="3">253.31</Val>
									<Val sGroup="4">245.41</Val>
									<Val sGroup="5">238.49</Val>
									<Val sGroup="6">99.93</Val>
									<Val sGroup="7">72.43</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R24 pickup (opposite adjacent)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R21 pickup (downstream same)" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R23 pickup (downstream same)" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream same)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R12 pickup (downstream opposite)" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R32 pickup (downstream opposite)" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream opposite)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU4" iedName="MU4" ldInst="MU" prefix="R42" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU4" iedName="MU4" ldInst="MU" prefix="R42" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R25" desc="overcurrent relay at B2 on L25, looking towards B5" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R25PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B5" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">379.31</Val>
									<Val sGroup="2">283.14</Val>
									<Val sGroup="3">340.28</Val>
									<Val sGroup="4">286.08</Val>
									<Val sGroup="5">175.14</Val>
									<Val sGroup="6">202.45</Val>
									<Val sGroup="7">83.78</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R52 pickup (opposite adjacent)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R51 pickup (downstream same)" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream same)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream same)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R15 pickup (downstream opposite)" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream opposite)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream opposite)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU2" iedName="MU2" ldInst="MU" prefix="R25" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU2" iedName="MU2" ldInst="MU" prefix="R25" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R52" desc="overcurrent relay at B5 on L25, looking towards B2" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R52PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B2" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">281.95</Val>
									<Val sGroup="2">299.32</Val>
									<Val sGroup="3">296.07</Val>
									<Val sGroup="4">181.9</Val>
									<Val sGroup="5">154.4</Val>
									<Val sGroup="6">135.47</Val>
									<Val sGroup="7">99.4</Val>
									<Val sGroup="8">71.9</Val>
									<Val sGroup="9">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R25 pickup (opposite adjacent)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R21 pickup (downstream same)" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R23 pickup (downstream same)" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream same)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R12 pickup (downstream opposite)" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L12;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R32 pickup (downstream opposite)" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream opposite)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU5" iedName="MU5" ldInst="MU" prefix="R52" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU5" iedName="MU5" ldInst="MU" prefix="R52" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R34" desc="overcurrent relay at B3 on L34, looking towards B4" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R34PROT/gcbStatus"/>
						<SettingControl numOfSGs="13" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B4" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">372.82</Val>
									<Val sGroup="2">375.36</Val>
									<Val sGroup="3">313.42</Val>
									<Val sGroup="4">172.61</Val>
									<Val sGroup="5">212.9</Val>
									<Val sGroup="6">185.04</Val>
									<Val sGroup="7">115.47</Val>
									<Val sGroup="8">55.34</Val>
									<Val sGroup="9">50</Val>
									<Val sGroup="10">223.55</Val>
									<Val sGroup="11">249.97</Val>
									<Val sGroup="12">250.74</Val>
									<Val sGroup="13">259.03</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
									<Val sGroup="13">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
								<Val sGroup="13">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R43 pickup (opposite adjacent)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream same)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream same)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream same)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream same)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream opposite)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream opposite)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream opposite)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream opposite)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU3" iedName="MU3" ldInst="MU" prefix="R34" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU3" iedName="MU3" ldInst="MU" prefix="R34" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R43" desc="overcurrent relay at B4 on L34, looking towards B3" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R43PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B3" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">442.42</Val>
									<Val sGroup="2">400.21</Val>
									<Val sGroup="3">430.87</Val>
									<Val sGroup="4">209.28</Val>
									<Val sGroup="5">171.78</Val>
									<Val sGroup="6">141.61</Val>
									<Val sGroup="7">96.78</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R34 pickup (opposite adjacent)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R32 pickup (downstream same)" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R23 pickup (downstream opposite)" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L23;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU4" iedName="MU4" ldInst="MU" prefix="R43" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU4" iedName="MU4" ldInst="MU" prefix="R43" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R45" desc="overcurrent relay at B4 on L45, looking towards B5" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R45PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B5" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">254.49</Val>
									<Val sGroup="2">226.99</Val>
									<Val sGroup="3">333.15</Val>
									<Val sGroup="4">271.87</Val>
									<Val sGroup="5">144.49</Val>
									<Val sGroup="6">116.99</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R54 pickup (opposite adjacent)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R51 pickup (downstream same)" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream same)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream same)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R15 pickup (downstream opposite)" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream opposite)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream opposite)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU4" iedName="MU4" ldInst="MU" prefix="R45" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU4" iedName="MU4" ldInst="MU" prefix="R45" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R54" desc="overcurrent relay at B5 on L45, looking towards B4" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R54PROT/gcbStatus"/>
						<SettingControl numOfSGs="13" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B4" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">475.3</Val>
									<Val sGroup="2">455.65</Val>
									<Val sGroup="3">369.66</Val>
									<Val sGroup="4">254.13</Val>
									<Val sGroup="5">146.91</Val>
									<Val sGroup="6">155.62</Val>
									<Val sGroup="7">127.19</Val>
									<Val sGroup="8">64.41</Val>
									<Val sGroup="9">486.47</Val>
									<Val sGroup="10">495.86</Val>
									<Val sGroup="11">548.41</Val>
									<Val sGroup="12">557.09</Val>
									<Val sGroup="13">560.19</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
									<Val sGroup="13">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
								<Val sGroup="13">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R45 pickup (opposite adjacent)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream same)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R43 pickup (downstream same)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream same)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream same)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream opposite)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R34 pickup (downstream opposite)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream opposite)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream opposite)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU5" iedName="MU5" ldInst="MU" prefix="R54" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU5" iedName="MU5" ldInst="MU" prefix="R54" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R47" desc="overcurrent relay at B4 on L47, looking towards B7" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R47PROT/gcbStatus"/>
						<SettingControl numOfSGs="10" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B7" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">856.32</Val>
									<Val sGroup="2">697.52</Val>
									<Val sGroup="3">691.48</Val>
									<Val sGroup="4">586.67</Val>
									<Val sGroup="5">404</Val>
									<Val sGroup="6">204.07</Val>
									<Val sGroup="7">620.43</Val>
									<Val sGroup="8">621.52</Val>
									<Val sGroup="9">712.93</Val>
									<Val sGroup="10">864.25</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R74 pickup (opposite adjacent)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R78 pickup (downstream same)" iedName="R78" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R79 pickup (downstream same)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R87 pickup (downstream opposite)" iedName="R87" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R97 pickup (downstream opposite)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU4" iedName="MU4" ldInst="MU" prefix="R47" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU4" iedName="MU4" ldInst="MU" prefix="R47" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R74" desc="overcurrent relay at B7 on L47, looking towards B4" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R74PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B4" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">370.29</Val>
									<Val sGroup="2">300.31</Val>
									<Val sGroup="3">165.55</Val>
									<Val sGroup="4">180.91</Val>
									<Val sGroup="5">115.55</Val>
									<Val sGroup="6">90.55</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R47 pickup (opposite adjacent)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream same)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R43 pickup (downstream same)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream same)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream same)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream opposite)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R34 pickup (downstream opposite)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream opposite)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream opposite)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU7" iedName="MU7" ldInst="MU" prefix="R74" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU7" iedName="MU7" ldInst="MU" prefix="R74" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R49" desc="overcurrent relay at B4 on L49, looking towards B9" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R49PROT/gcbStatus"/>
						<SettingControl numOfSGs="12" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B9" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">472.17</Val>
									<Val sGroup="2">351.36</Val>
									<Val sGroup="3">364.39</Val>
									<Val sGroup="4">373.98</Val>
									<Val sGroup="5">375.38</Val>
									<Val sGroup="6">330.46</Val>
									<Val sGroup="7">244.16</Val>
									<Val sGroup="8">383.17</Val>
									<Val sGroup="9">384.68</Val>
									<Val sGroup="10">405.05</Val>
									<Val sGroup="11">422.08</Val>
									<Val sGroup="12">425.32</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R94 pickup (opposite adjacent)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R97 pickup (downstream same)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R910 pickup (downstream same)" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R914 pickup (downstream same)" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R79 pickup (downstream opposite)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R109 pickup (downstream opposite)" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R149 pickup (downstream opposite)" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU4" iedName="MU4" ldInst="MU" prefix="R49" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU4" iedName="MU4" ldInst="MU" prefix="R49" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R94" desc="overcurrent relay at B9 on L49, looking towards B4" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R94PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B4" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">202.89</Val>
									<Val sGroup="2">157.89</Val>
									<Val sGroup="3">135.39</Val>
									<Val sGroup="4">124.9</Val>
									<Val sGroup="5">139.46</Val>
									<Val sGroup="6">78.15</Val>
									<Val sGroup="7">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R49 pickup (opposite adjacent)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R42 pickup (downstream same)" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R43 pickup (downstream same)" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream same)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream same)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R24 pickup (downstream opposite)" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L24;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R34 pickup (downstream opposite)" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L34;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream opposite)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream opposite)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU9" iedName="MU9" ldInst="MU" prefix="R94" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU9" iedName="MU9" ldInst="MU" prefix="R94" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R56" desc="overcurrent relay at B5 on L56, looking towards B6" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R56PROT/gcbStatus"/>
						<SettingControl numOfSGs="12" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B6" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">727.99</Val>
									<Val sGroup="2">479.21</Val>
									<Val sGroup="3">536.93</Val>
									<Val sGroup="4">505.69</Val>
									<Val sGroup="5">381.74</Val>
									<Val sGroup="6">314.9</Val>
									<Val sGroup="7">177.51</Val>
									<Val sGroup="8">639.83</Val>
									<Val sGroup="9">760.4</Val>
									<Val sGroup="10">793.31</Val>
									<Val sGroup="11">826.13</Val>
									<Val sGroup="12">858.7</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R65 pickup (opposite adjacent)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R611 pickup (downstream same)" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R612 pickup (downstream same)" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R613 pickup (downstream same)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R116 pickup (downstream opposite)" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R126 pickup (downstream opposite)" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R136 pickup (downstream opposite)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU5" iedName="MU5" ldInst="MU" prefix="R56" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU5" iedName="MU5" ldInst="MU" prefix="R56" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R65" desc="overcurrent relay at B6 on L56, looking towards B5" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R65PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B5" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">277.6</Val>
									<Val sGroup="2">225.3</Val>
									<Val sGroup="3">146.38</Val>
									<Val sGroup="4">106.38</Val>
									<Val sGroup="5">148.58</Val>
									<Val sGroup="6">66.38</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R56 pickup (opposite adjacent)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R51 pickup (downstream same)" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R52 pickup (downstream same)" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R54 pickup (downstream same)" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R15 pickup (downstream opposite)" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L15;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R25 pickup (downstream opposite)" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L25;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R45 pickup (downstream opposite)" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L45;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU6" iedName="MU6" ldInst="MU" prefix="R65" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU6" iedName="MU6" ldInst="MU" prefix="R65" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R611" desc="overcurrent relay at B6 on L611, looking towards B11" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R611PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B11" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">729.81</Val>
									<Val sGroup="2">403.7</Val>
									<Val sGroup="3">670.1</Val>
									<Val sGroup="4">593.91</Val>
									<Val sGroup="5">443.06</Val>
									<Val sGroup="6">145.66</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R116 pickup (opposite adjacent)" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1110 pickup (downstream same)" iedName="R1110" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1011 pickup (downstream opposite)" iedName="R1011" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU6" iedName="MU6" ldInst="MU" prefix="R611" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU6" iedName="MU6" ldInst="MU" prefix="R611" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R116" desc="overcurrent relay at B11 on L611, looking towards B6" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R116PROT/gcbStatus"/>
						<SettingControl numOfSGs="13" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B6" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">235.82</Val>
									<Val sGroup="2">210.82</Val>
									<Val sGroup="3">202.52</Val>
									<Val sGroup="4">160.82</Val>
									<Val sGroup="5">197.07</Val>
									<Val sGroup="6">210.78</Val>
									<Val sGroup="7">170.19</Val>
									<Val sGroup="8">50</Val>
									<Val sGroup="9">90.02</Val>
									<Val sGroup="10">173.78</Val>
									<Val sGroup="11">251.42</Val>
									<Val sGroup="12">282.77</Val>
									<Val sGroup="13">347.62</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
									<Val sGroup="11">0.025</Val>
									<Val sGroup="12">0.025</Val>
									<Val sGroup="13">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
								<Val sGroup="11">standard inverse/IEC</Val>
								<Val sGroup="12">standard inverse/IEC</Val>
								<Val sGroup="13">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R611 pickup (opposite adjacent)" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream same)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R612 pickup (downstream same)" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R613 pickup (downstream same)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream opposite)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R126 pickup (downstream opposite)" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R136 pickup (downstream opposite)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU11" iedName="MU11" ldInst="MU" prefix="R116" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU11" iedName="MU11" ldInst="MU" prefix="R116" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R612" desc="overcurrent relay at B6 on L612, looking towards B12" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R612PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B12" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">584.59</Val>
									<Val sGroup="2">554.22</Val>
									<Val sGroup="3">322.16</Val>
									<Val sGroup="4">334.24</Val>
									<Val sGroup="5">269.46</Val>
									<Val sGroup="6">817.5</Val>
									<Val sGroup="7">921.76</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R126 pickup (opposite adjacent)" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1213 pickup (downstream same)" iedName="R1213" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1312 pickup (downstream opposite)" iedName="R1312" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU6" iedName="MU6" ldInst="MU" prefix="R612" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU6" iedName="MU6" ldInst="MU" prefix="R612" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R126" desc="overcurrent relay at B12 on L612, looking towards B6" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R126PROT/gcbStatus"/>
						<SettingControl numOfSGs="10" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B6" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">87.18</Val>
									<Val sGroup="2">79.68</Val>
									<Val sGroup="3">128.19</Val>
									<Val sGroup="4">65.03</Val>
									<Val sGroup="5">72.7</Val>
									<Val sGroup="6">72</Val>
									<Val sGroup="7">57.87</Val>
									<Val sGroup="8">50</Val>
									<Val sGroup="9">262.29</Val>
									<Val sGroup="10">318.69</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R612 pickup (opposite adjacent)" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream same)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R611 pickup (downstream same)" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R613 pickup (downstream same)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream opposite)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R116 pickup (downstream opposite)" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R136 pickup (downstream opposite)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU12" iedName="MU12" ldInst="MU" prefix="R126" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU12" iedName="MU12" ldInst="MU" prefix="R126" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R613" desc="overcurrent relay at B6 on L613, looking towards B13" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R613PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B13" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">531.87</Val>
									<Val sGroup="2">412.08</Val>
									<Val sGroup="3">484.35</Val>
									<Val sGroup="4">327.93</Val>
									<Val sGroup="5">188.93</Val>
									<Val sGroup="6">153.93</Val>
									<Val sGroup="7">150.13</Val>
									<Val sGroup="8">740.68</Val>
									<Val sGroup="9">932.33</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R136 pickup (opposite adjacent)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1312 pickup (downstream same)" iedName="R1312" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1314 pickup (downstream same)" iedName="R1314" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1213 pickup (downstream opposite)" iedName="R1213" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1413 pickup (downstream opposite)" iedName="R1413" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU6" iedName="MU6" ldInst="MU" prefix="R613" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU6" iedName="MU6" ldInst="MU" prefix="R613" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R136" desc="overcurrent relay at B13 on L613, looking towards B6" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R136PROT/gcbStatus"/>
						<SettingControl numOfSGs="9" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B6" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">304.66</Val>
									<Val sGroup="2">159.33</Val>
									<Val sGroup="3">136.94</Val>
									<Val sGroup="4">163.78</Val>
									<Val sGroup="5">151.9</Val>
									<Val sGroup="6">70.14</Val>
									<Val sGroup="7">52.64</Val>
									<Val sGroup="8">57.73</Val>
									<Val sGroup="9">307.5</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R613 pickup (opposite adjacent)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R65 pickup (downstream same)" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R611 pickup (downstream same)" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R612 pickup (downstream same)" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R56 pickup (downstream opposite)" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L56;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R116 pickup (downstream opposite)" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R126 pickup (downstream opposite)" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU13" iedName="MU13" ldInst="MU" prefix="R136" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU13" iedName="MU13" ldInst="MU" prefix="R136" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R78" desc="overcurrent relay at B7 on L78, looking towards B8" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R78PROT/gcbStatus"/>
						<SettingControl numOfSGs="2" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B8" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">289.15</Val>
									<Val sGroup="2">111.85</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R87 pickup (opposite adjacent)" iedName="R87" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU7" iedName="MU7" ldInst="MU" prefix="R78" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU7" iedName="MU7" ldInst="MU" prefix="R78" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R87" desc="overcurrent relay at B8 on L78, looking towards B7" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R87PROT/gcbStatus"/>
						<SettingControl numOfSGs="2" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B7" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">50</Val>
									<Val sGroup="2">964.51</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R78 pickup (opposite adjacent)" iedName="R78" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream same)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R79 pickup (downstream same)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream opposite)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R97 pickup (downstream opposite)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU8" iedName="MU8" ldInst="MU" prefix="R87" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU8" iedName="MU8" ldInst="MU" prefix="R87" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R79" desc="overcurrent relay at B7 on L79, looking towards B9" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R79PROT/gcbStatus"/>
						<SettingControl numOfSGs="8" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B9" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">557.25</Val>
									<Val sGroup="2">479.95</Val>
									<Val sGroup="3">481.68</Val>
									<Val sGroup="4">436.88</Val>
									<Val sGroup="5">272.96</Val>
									<Val sGroup="6">484.83</Val>
									<Val sGroup="7">487.52</Val>
									<Val sGroup="8">489.29</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R97 pickup (opposite adjacent)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream same)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R910 pickup (downstream same)" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R914 pickup (downstream same)" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream opposite)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R109 pickup (downstream opposite)" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R149 pickup (downstream opposite)" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU7" iedName="MU7" ldInst="MU" prefix="R79" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU7" iedName="MU7" ldInst="MU" prefix="R79" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R97" desc="overcurrent relay at B9 on L79, looking towards B7" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R97PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B7" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">393.03</Val>
									<Val sGroup="2">390.91</Val>
									<Val sGroup="3">245.44</Val>
									<Val sGroup="4">221.77</Val>
									<Val sGroup="5">165.44</Val>
									<Val sGroup="6">125.44</Val>
									<Val sGroup="7">85.44</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R79 pickup (opposite adjacent)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R74 pickup (downstream same)" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R78 pickup (downstream same)" iedName="R78" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R47 pickup (downstream opposite)" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L47;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R87 pickup (downstream opposite)" iedName="R87" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L78;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU9" iedName="MU9" ldInst="MU" prefix="R97" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU9" iedName="MU9" ldInst="MU" prefix="R97" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R910" desc="overcurrent relay at B9 on L910, looking towards B10" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R910PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B10" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">725.62</Val>
									<Val sGroup="2">788.08</Val>
									<Val sGroup="3">387.46</Val>
									<Val sGroup="4">501.96</Val>
									<Val sGroup="5">493.33</Val>
									<Val sGroup="6">253.24</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R109 pickup (opposite adjacent)" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1011 pickup (downstream same)" iedName="R1011" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1110 pickup (downstream opposite)" iedName="R1110" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU9" iedName="MU9" ldInst="MU" prefix="R910" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU9" iedName="MU9" ldInst="MU" prefix="R910" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R109" desc="overcurrent relay at B10 on L910, looking towards B9" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R109PROT/gcbStatus"/>
						<SettingControl numOfSGs="8" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B9" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">199.34</Val>
									<Val sGroup="2">179.34</Val>
									<Val sGroup="3">159.34</Val>
									<Val sGroup="4">218.33</Val>
									<Val sGroup="5">217.94</Val>
									<Val sGroup="6">179.83</Val>
									<Val sGroup="7">79.34</Val>
									<Val sGroup="8">50.17</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R910 pickup (opposite adjacent)" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream same)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R97 pickup (downstream same)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R914 pickup (downstream same)" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream opposite)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R79 pickup (downstream opposite)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R149 pickup (downstream opposite)" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU10" iedName="MU10" ldInst="MU" prefix="R109" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU10" iedName="MU10" ldInst="MU" prefix="R109" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R914" desc="overcurrent relay at B9 on L914, looking towards B14" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R914PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B14" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">688.79</Val>
									<Val sGroup="2">752.01</Val>
									<Val sGroup="3">491.79</Val>
									<Val sGroup="4">515.22</Val>
									<Val sGroup="5">500.82</Val>
									<Val sGroup="6">283.1</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R149 pickup (opposite adjacent)" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1413 pickup (downstream same)" iedName="R1413" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1314 pickup (downstream opposite)" iedName="R1314" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU9" iedName="MU9" ldInst="MU" prefix="R914" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU9" iedName="MU9" ldInst="MU" prefix="R914" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R149" desc="overcurrent relay at B14 on L914, looking towards B9" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R149PROT/gcbStatus"/>
						<SettingControl numOfSGs="10" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B9" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">222.74</Val>
									<Val sGroup="2">200.24</Val>
									<Val sGroup="3">177.74</Val>
									<Val sGroup="4">247.44</Val>
									<Val sGroup="5">248.57</Val>
									<Val sGroup="6">206.29</Val>
									<Val sGroup="7">87.74</Val>
									<Val sGroup="8">65.24</Val>
									<Val sGroup="9">50</Val>
									<Val sGroup="10">56.5</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R914 pickup (opposite adjacent)" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R94 pickup (downstream same)" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R97 pickup (downstream same)" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R910 pickup (downstream same)" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R49 pickup (downstream opposite)" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L49;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R79 pickup (downstream opposite)" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L79;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R109 pickup (downstream opposite)" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU14" iedName="MU14" ldInst="MU" prefix="R149" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU14" iedName="MU14" ldInst="MU" prefix="R149" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1011" desc="overcurrent relay at B10 on L1011, looking towards B11" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1011PROT/gcbStatus"/>
						<SettingControl numOfSGs="6" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B11" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">487.75</Val>
									<Val sGroup="2">273.1</Val>
									<Val sGroup="3">278.39</Val>
									<Val sGroup="4">271.49</Val>
									<Val sGroup="5">138.1</Val>
									<Val sGroup="6">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1110 pickup (opposite adjacent)" iedName="R1110" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R116 pickup (downstream same)" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R611 pickup (downstream opposite)" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L611;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU10" iedName="MU10" ldInst="MU" prefix="R1011" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU10" iedName="MU10" ldInst="MU" prefix="R1011" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1110" desc="overcurrent relay at B11 on L1011, looking towards B10" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1110PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B10" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">429.44</Val>
									<Val sGroup="2">427</Val>
									<Val sGroup="3">237.27</Val>
									<Val sGroup="4">256.17</Val>
									<Val sGroup="5">155.2</Val>
									<Val sGroup="6">117.7</Val>
									<Val sGroup="7">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1011 pickup (opposite adjacent)" iedName="R1011" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1011;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R109 pickup (downstream same)" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R910 pickup (downstream opposite)" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L910;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU11" iedName="MU11" ldInst="MU" prefix="R1110" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU11" iedName="MU11" ldInst="MU" prefix="R1110" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1213" desc="overcurrent relay at B12 on L1213, looking towards B13" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1213PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B13" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">221.23</Val>
									<Val sGroup="2">176.23</Val>
									<Val sGroup="3">253.93</Val>
									<Val sGroup="4">248.58</Val>
									<Val sGroup="5">159</Val>
									<Val sGroup="6">86.23</Val>
									<Val sGroup="7">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1312 pickup (opposite adjacent)" iedName="R1312" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R136 pickup (downstream same)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1314 pickup (downstream same)" iedName="R1314" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R613 pickup (downstream opposite)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1413 pickup (downstream opposite)" iedName="R1413" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU12" iedName="MU12" ldInst="MU" prefix="R1213" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU12" iedName="MU12" ldInst="MU" prefix="R1213" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1312" desc="overcurrent relay at B13 on L1213, looking towards B12" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1312PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B12" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">423.85</Val>
									<Val sGroup="2">372.54</Val>
									<Val sGroup="3">288.85</Val>
									<Val sGroup="4">243.85</Val>
									<Val sGroup="5">198.85</Val>
									<Val sGroup="6">153.85</Val>
									<Val sGroup="7">108.85</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1213 pickup (opposite adjacent)" iedName="R1213" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R126 pickup (downstream same)" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R612 pickup (downstream opposite)" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L612;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU13" iedName="MU13" ldInst="MU" prefix="R1312" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU13" iedName="MU13" ldInst="MU" prefix="R1312" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1314" desc="overcurrent relay at B13 on L1314, looking towards B14" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1314PROT/gcbStatus"/>
						<SettingControl numOfSGs="7" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B14" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">471.24</Val>
									<Val sGroup="2">468.1</Val>
									<Val sGroup="3">291.34</Val>
									<Val sGroup="4">266.54</Val>
									<Val sGroup="5">160.86</Val>
									<Val sGroup="6">120.86</Val>
									<Val sGroup="7">50</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1413 pickup (opposite adjacent)" iedName="R1413" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R149 pickup (downstream same)" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R914 pickup (downstream opposite)" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L914;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU13" iedName="MU13" ldInst="MU" prefix="R1314" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU13" iedName="MU13" ldInst="MU" prefix="R1314" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="R1413" desc="overcurrent relay at B14 on L1314, looking towards B13" type="relay" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="PROT">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsStatus" desc="status: pickup, direction, trip, active_group, health">
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="dirGeneral" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="GGIO" lnInst="1" doName="IntIn1" daName="stVal" fc="ST"/>
							<FCDA ldInst="PROT" lnClass="LLN0" doName="Health" daName="stVal" fc="ST"/>
						</DataSet>
						<Inputs>
							<ExtRef desc="breaker of R12 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R21 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R15 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R51 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R23 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R32 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R24 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R42 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R25 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R52 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R34 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R43 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R45 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R54 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R47 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R74 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R49 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R94 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R56 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R65 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R611 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R116 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R612 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R126 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R613 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R136 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R78 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R87 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R79 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R97 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R910 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R109 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R914 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R149 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1011 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1110 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1213 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1312 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1314 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="breaker of R1413 closed" iedName="GRID" ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=breaker;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S1 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S1" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S2 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S2" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S3 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S3" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S6 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S6" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
							<ExtRef desc="source S8 in service" iedName="GRID" ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" intAddr="role=grid_condition;sig=source;source=S8" serviceType="GOOSE" srcLDInst="STATE" srcLNClass="LLN0" srcCBName="gcbGrid"/>
						</Inputs>
						<GSEControl desc="relay status" name="gcbStatus" datSet="dsStatus" confRev="1" type="GOOSE" appID="R1413PROT/gcbStatus"/>
						<SettingControl numOfSGs="10" actSG="1"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="directional overcurrent towards B13" lnClass="PTOC" inst="1" lnType="PTOC_Dir">
						<DOI name="StrVal">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">474.2</Val>
									<Val sGroup="2">415.82</Val>
									<Val sGroup="3">396.88</Val>
									<Val sGroup="4">243.04</Val>
									<Val sGroup="5">143.5</Val>
									<Val sGroup="6">50</Val>
									<Val sGroup="7">354.62</Val>
									<Val sGroup="8">427.75</Val>
									<Val sGroup="9">428.31</Val>
									<Val sGroup="10">487.93</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmMult">
							<SDI name="setMag">
								<DAI name="f">
									<Val sGroup="1">0.025</Val>
									<Val sGroup="2">0.025</Val>
									<Val sGroup="3">0.025</Val>
									<Val sGroup="4">0.025</Val>
									<Val sGroup="5">0.025</Val>
									<Val sGroup="6">0.025</Val>
									<Val sGroup="7">0.025</Val>
									<Val sGroup="8">0.025</Val>
									<Val sGroup="9">0.025</Val>
									<Val sGroup="10">0.025</Val>
								</DAI>
							</SDI>
						</DOI>
						<DOI name="TmACrv">
							<DAI name="setCharact">
								<Val sGroup="1">standard inverse/IEC</Val>
								<Val sGroup="2">standard inverse/IEC</Val>
								<Val sGroup="3">standard inverse/IEC</Val>
								<Val sGroup="4">standard inverse/IEC</Val>
								<Val sGroup="5">standard inverse/IEC</Val>
								<Val sGroup="6">standard inverse/IEC</Val>
								<Val sGroup="7">standard inverse/IEC</Val>
								<Val sGroup="8">standard inverse/IEC</Val>
								<Val sGroup="9">standard inverse/IEC</Val>
								<Val sGroup="10">standard inverse/IEC</Val>
							</DAI>
						</DOI>
						<Inputs>
							<ExtRef desc="R1314 pickup (opposite adjacent)" iedName="R1314" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=opposite_adjacent;line=L1314;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R136 pickup (downstream same)" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1312 pickup (downstream same)" iedName="R1312" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_same;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R613 pickup (downstream opposite)" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L613;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="R1213 pickup (downstream opposite)" iedName="R1213" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Str" daName="general" intAddr="role=downstream_opposite;line=L1213;sig=pickup" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
							<ExtRef desc="own current current from MU14" iedName="MU14" ldInst="MU" prefix="R1413" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" intAddr="role=measurement;sig=current" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
							<ExtRef desc="own current quality from MU14" iedName="MU14" ldInst="MU" prefix="R1413" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" intAddr="role=measurement;sig=quality" serviceType="SMV" srcLDInst="MU" srcLNClass="LLN0" srcCBName="smvMeas"/>
						</Inputs>
					</LN>
					<LN desc="IntIn1: active setting group" lnClass="GGIO" inst="1" lnType="GGIO_ActSG"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="GRID" desc="grid-state publisher: breaker and source states" type="grid" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="STATE">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsGrid" desc="grid condition: breakers in relay order, then sources">
							<FCDA ldInst="STATE" prefix="BRK_R12" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R21" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R15" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R51" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R23" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R32" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R24" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R42" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R25" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R52" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R34" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R43" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R45" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R54" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R47" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R74" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R49" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R94" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R56" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R65" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R611" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R116" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R612" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R126" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R613" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R136" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R78" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R87" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R79" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R97" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R910" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R109" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R914" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R149" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1011" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1110" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1213" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1312" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1314" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="BRK_R1413" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="SRC_S1" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="SRC_S2" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="SRC_S3" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="SRC_S6" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
							<FCDA ldInst="STATE" prefix="SRC_S8" lnClass="GGIO" lnInst="1" doName="Ind1" daName="stVal" fc="ST"/>
						</DataSet>
						<GSEControl desc="grid condition" name="gcbGrid" datSet="dsGrid" confRev="1" type="GOOSE" appID="GRIDSTATE/gcbGrid"/>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="Ind1: breaker of R12 (L12 at B1) closed" prefix="BRK_R12" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R12 trip" iedName="R12" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R12;line=L12" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R21 (L12 at B2) closed" prefix="BRK_R21" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R21 trip" iedName="R21" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R21;line=L12" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R15 (L15 at B1) closed" prefix="BRK_R15" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R15 trip" iedName="R15" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R15;line=L15" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R51 (L15 at B5) closed" prefix="BRK_R51" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R51 trip" iedName="R51" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R51;line=L15" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R23 (L23 at B2) closed" prefix="BRK_R23" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R23 trip" iedName="R23" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R23;line=L23" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R32 (L23 at B3) closed" prefix="BRK_R32" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R32 trip" iedName="R32" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R32;line=L23" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R24 (L24 at B2) closed" prefix="BRK_R24" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R24 trip" iedName="R24" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R24;line=L24" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R42 (L24 at B4) closed" prefix="BRK_R42" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R42 trip" iedName="R42" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R42;line=L24" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R25 (L25 at B2) closed" prefix="BRK_R25" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R25 trip" iedName="R25" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R25;line=L25" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R52 (L25 at B5) closed" prefix="BRK_R52" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R52 trip" iedName="R52" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R52;line=L25" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R34 (L34 at B3) closed" prefix="BRK_R34" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R34 trip" iedName="R34" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R34;line=L34" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R43 (L34 at B4) closed" prefix="BRK_R43" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R43 trip" iedName="R43" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R43;line=L34" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R45 (L45 at B4) closed" prefix="BRK_R45" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R45 trip" iedName="R45" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R45;line=L45" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R54 (L45 at B5) closed" prefix="BRK_R54" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R54 trip" iedName="R54" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R54;line=L45" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R47 (L47 at B4) closed" prefix="BRK_R47" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R47 trip" iedName="R47" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R47;line=L47" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R74 (L47 at B7) closed" prefix="BRK_R74" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R74 trip" iedName="R74" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R74;line=L47" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R49 (L49 at B4) closed" prefix="BRK_R49" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R49 trip" iedName="R49" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R49;line=L49" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R94 (L49 at B9) closed" prefix="BRK_R94" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R94 trip" iedName="R94" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R94;line=L49" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R56 (L56 at B5) closed" prefix="BRK_R56" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R56 trip" iedName="R56" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R56;line=L56" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R65 (L56 at B6) closed" prefix="BRK_R65" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R65 trip" iedName="R65" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R65;line=L56" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R611 (L611 at B6) closed" prefix="BRK_R611" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R611 trip" iedName="R611" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R611;line=L611" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R116 (L611 at B11) closed" prefix="BRK_R116" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R116 trip" iedName="R116" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R116;line=L611" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R612 (L612 at B6) closed" prefix="BRK_R612" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R612 trip" iedName="R612" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R612;line=L612" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R126 (L612 at B12) closed" prefix="BRK_R126" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R126 trip" iedName="R126" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R126;line=L612" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R613 (L613 at B6) closed" prefix="BRK_R613" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R613 trip" iedName="R613" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R613;line=L613" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R136 (L613 at B13) closed" prefix="BRK_R136" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R136 trip" iedName="R136" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R136;line=L613" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R78 (L78 at B7) closed" prefix="BRK_R78" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R78 trip" iedName="R78" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R78;line=L78" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R87 (L78 at B8) closed" prefix="BRK_R87" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R87 trip" iedName="R87" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R87;line=L78" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R79 (L79 at B7) closed" prefix="BRK_R79" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R79 trip" iedName="R79" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R79;line=L79" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R97 (L79 at B9) closed" prefix="BRK_R97" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R97 trip" iedName="R97" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R97;line=L79" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R910 (L910 at B9) closed" prefix="BRK_R910" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R910 trip" iedName="R910" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R910;line=L910" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R109 (L910 at B10) closed" prefix="BRK_R109" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R109 trip" iedName="R109" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R109;line=L910" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R914 (L914 at B9) closed" prefix="BRK_R914" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R914 trip" iedName="R914" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R914;line=L914" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R149 (L914 at B14) closed" prefix="BRK_R149" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R149 trip" iedName="R149" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R149;line=L914" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1011 (L1011 at B10) closed" prefix="BRK_R1011" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1011 trip" iedName="R1011" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1011;line=L1011" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1110 (L1011 at B11) closed" prefix="BRK_R1110" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1110 trip" iedName="R1110" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1110;line=L1011" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1213 (L1213 at B12) closed" prefix="BRK_R1213" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1213 trip" iedName="R1213" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1213;line=L1213" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1312 (L1213 at B13) closed" prefix="BRK_R1312" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1312 trip" iedName="R1312" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1312;line=L1213" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1314 (L1314 at B13) closed" prefix="BRK_R1314" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1314 trip" iedName="R1314" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1314;line=L1314" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: breaker of R1413 (L1314 at B14) closed" prefix="BRK_R1413" lnClass="GGIO" inst="1" lnType="GGIO_Ind">
						<Inputs>
							<ExtRef desc="R1413 trip" iedName="R1413" ldInst="PROT" lnClass="PTOC" lnInst="1" doName="Op" daName="general" intAddr="role=trip;sig=trip;relay=R1413;line=L1314" serviceType="GOOSE" srcLDInst="PROT" srcLNClass="LLN0" srcCBName="gcbStatus"/>
						</Inputs>
					</LN>
					<LN desc="Ind1: source S1 at B1 in service" prefix="SRC_S1" lnClass="GGIO" inst="1" lnType="GGIO_Ind"/>
					<LN desc="Ind1: source S2 at B2 in service" prefix="SRC_S2" lnClass="GGIO" inst="1" lnType="GGIO_Ind"/>
					<LN desc="Ind1: source S3 at B3 in service" prefix="SRC_S3" lnClass="GGIO" inst="1" lnType="GGIO_Ind"/>
					<LN desc="Ind1: source S6 at B6 in service" prefix="SRC_S6" lnClass="GGIO" inst="1" lnType="GGIO_Ind"/>
					<LN desc="Ind1: source S8 at B8 in service" prefix="SRC_S8" lnClass="GGIO" inst="1" lnType="GGIO_Ind"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU1" desc="merging unit of B1" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R12, R15">
							<FCDA ldInst="MU" prefix="R12" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R12" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R15" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R15" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B1" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU1MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R12" prefix="R12" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R15" prefix="R15" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU2" desc="merging unit of B2" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R21, R23, R24, R25">
							<FCDA ldInst="MU" prefix="R21" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R21" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R23" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R23" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R24" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R24" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R25" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R25" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B2" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU2MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R21" prefix="R21" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R23" prefix="R23" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R24" prefix="R24" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R25" prefix="R25" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU3" desc="merging unit of B3" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R32, R34">
							<FCDA ldInst="MU" prefix="R32" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R32" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R34" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R34" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B3" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU3MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R32" prefix="R32" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R34" prefix="R34" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU4" desc="merging unit of B4" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R42, R43, R45, R47, R49">
							<FCDA ldInst="MU" prefix="R42" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R42" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R43" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R43" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R45" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R45" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R47" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R47" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R49" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R49" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B4" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU4MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R42" prefix="R42" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R43" prefix="R43" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R45" prefix="R45" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R47" prefix="R47" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R49" prefix="R49" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU5" desc="merging unit of B5" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R51, R52, R54, R56">
							<FCDA ldInst="MU" prefix="R51" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R51" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R52" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R52" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R54" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R54" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R56" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R56" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B5" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU5MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R51" prefix="R51" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R52" prefix="R52" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R54" prefix="R54" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R56" prefix="R56" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU6" desc="merging unit of B6" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R65, R611, R612, R613">
							<FCDA ldInst="MU" prefix="R65" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R65" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R611" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R611" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R612" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R612" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R613" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R613" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B6" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU6MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R65" prefix="R65" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R611" prefix="R611" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R612" prefix="R612" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R613" prefix="R613" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU7" desc="merging unit of B7" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R74, R78, R79">
							<FCDA ldInst="MU" prefix="R74" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R74" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R78" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R78" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R79" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R79" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B7" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU7MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R74" prefix="R74" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R78" prefix="R78" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R79" prefix="R79" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU8" desc="merging unit of B8" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R87">
							<FCDA ldInst="MU" prefix="R87" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R87" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B8" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU8MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R87" prefix="R87" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU9" desc="merging unit of B9" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R94, R97, R910, R914">
							<FCDA ldInst="MU" prefix="R94" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R94" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R97" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R97" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R910" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R910" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R914" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R914" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B9" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU9MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R94" prefix="R94" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R97" prefix="R97" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R910" prefix="R910" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R914" prefix="R914" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU10" desc="merging unit of B10" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R109, R1011">
							<FCDA ldInst="MU" prefix="R109" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R109" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1011" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1011" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B10" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU10MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R109" prefix="R109" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1011" prefix="R1011" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU11" desc="merging unit of B11" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R116, R1110">
							<FCDA ldInst="MU" prefix="R116" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R116" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1110" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1110" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B11" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU11MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R116" prefix="R116" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1110" prefix="R1110" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU12" desc="merging unit of B12" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R126, R1213">
							<FCDA ldInst="MU" prefix="R126" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R126" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1213" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1213" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B12" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU12MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R126" prefix="R126" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1213" prefix="R1213" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU13" desc="merging unit of B13" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R136, R1312, R1314">
							<FCDA ldInst="MU" prefix="R136" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R136" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1312" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1312" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1314" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1314" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B13" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU13MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R136" prefix="R136" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1312" prefix="R1312" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1314" prefix="R1314" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<IED name="MU14" desc="merging unit of B14" type="merging-unit" manufacturer="ied project" configVersion="1">
		<AccessPoint name="AP1">
			<Server>
				<Authentication/>
				<LDevice inst="MU">
					<LN0 lnClass="LLN0" inst="" lnType="LLN0_Std">
						<DataSet name="dsMeas" desc="relay currents in mA, with quality: R149, R1413">
							<FCDA ldInst="MU" prefix="R149" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R149" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1413" lnClass="TCTR" lnInst="1" doName="Amp" daName="instMag.i" fc="MX"/>
							<FCDA ldInst="MU" prefix="R1413" lnClass="TCTR" lnInst="1" doName="Amp" daName="q" fc="MX"/>
						</DataSet>
						<SampledValueControl desc="currents of the relays at B14" name="smvMeas" datSet="dsMeas" confRev="1" smvID="MU14MU/smvMeas" smpRate="1000" nofASDU="1" smpMod="SmpPerSec">
							<SmvOpts sampleSynchronized="true"/>
						</SampledValueControl>
					</LN0>
					<LN lnClass="LPHD" inst="1" lnType="LPHD_Std"/>
					<LN desc="current measured by R149" prefix="R149" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
					<LN desc="current measured by R1413" prefix="R1413" lnClass="TCTR" inst="1" lnType="TCTR_mA"/>
				</LDevice>
			</Server>
		</AccessPoint>
	</IED>
	<DataTypeTemplates>
		<LNodeType id="LLN0_Std" lnClass="LLN0">
			<DO name="Mod" type="ENC_Mod"/>
			<DO name="Beh" type="ENS_Beh"/>
			<DO name="Health" type="ENS_Health"/>
			<DO name="NamPlt" type="LPL_LD"/>
		</LNodeType>
		<LNodeType id="LPHD_Std" lnClass="LPHD">
			<DO name="PhyNam" type="DPL_Std"/>
			<DO name="PhyHealth" type="ENS_Health"/>
			<DO name="Proxy" type="SPS_Std"/>
		</LNodeType>
		<LNodeType id="PTOC_Dir" lnClass="PTOC">
			<DO name="Beh" type="ENS_Beh"/>
			<DO name="Str" type="ACD_Str"/>
			<DO name="Op" type="ACT_Op"/>
			<DO name="StrVal" type="ASG_SG"/>
			<DO name="TmMult" type="ASG_SG"/>
			<DO name="TmACrv" type="CURVE_SG"/>
		</LNodeType>
		<LNodeType id="GGIO_ActSG" lnClass="GGIO">
			<DO name="Beh" type="ENS_Beh"/>
			<DO name="IntIn1" type="INS_Int"/>
		</LNodeType>
		<LNodeType id="GGIO_Ind" lnClass="GGIO">
			<DO name="Beh" type="ENS_Beh"/>
			<DO name="Ind1" type="SPS_Std"/>
		</LNodeType>
		<LNodeType id="TCTR_mA" lnClass="TCTR">
			<DO name="Beh" type="ENS_Beh"/>
			<DO name="Amp" type="SAV_mA"/>
		</LNodeType>
		<DOType id="ENC_Mod" cdc="ENC">
			<DA name="stVal" fc="ST" bType="Enum" type="BehaviourModeKind" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
			<DA name="ctlModel" fc="CF" bType="Enum" type="CtlModelKind">
				<Val>status-only</Val>
			</DA>
		</DOType>
		<DOType id="ENS_Beh" cdc="ENS">
			<DA name="stVal" fc="ST" bType="Enum" type="BehaviourModeKind" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="ENS_Health" cdc="ENS">
			<DA name="stVal" fc="ST" bType="Enum" type="HealthKind" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="LPL_LD" cdc="LPL">
			<DA name="vendor" fc="DC" bType="VisString255"/>
			<DA name="swRev" fc="DC" bType="VisString255"/>
			<DA name="d" fc="DC" bType="VisString255"/>
			<DA name="configRev" fc="DC" bType="VisString255"/>
			<DA name="ldNs" fc="EX" bType="VisString255">
				<Val>IEC 61850-7-4:2007B</Val>
			</DA>
		</DOType>
		<DOType id="DPL_Std" cdc="DPL">
			<DA name="vendor" fc="DC" bType="VisString255"/>
			<DA name="hwRev" fc="DC" bType="VisString255"/>
			<DA name="swRev" fc="DC" bType="VisString255"/>
			<DA name="serNum" fc="DC" bType="VisString255"/>
		</DOType>
		<DOType id="SPS_Std" cdc="SPS">
			<DA name="stVal" fc="ST" bType="BOOLEAN" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="ACD_Str" cdc="ACD">
			<DA name="general" fc="ST" bType="BOOLEAN" dchg="true"/>
			<DA name="dirGeneral" fc="ST" bType="Enum" type="FaultDirectionKind" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="ACT_Op" cdc="ACT">
			<DA name="general" fc="ST" bType="BOOLEAN" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="INS_Int" cdc="INS">
			<DA name="stVal" fc="ST" bType="INT32" dchg="true"/>
			<DA name="q" fc="ST" bType="Quality" qchg="true"/>
			<DA name="t" fc="ST" bType="Timestamp"/>
		</DOType>
		<DOType id="ASG_SG" cdc="ASG">
			<DA name="setMag" fc="SG" bType="Struct" type="AnalogueValue_f"/>
		</DOType>
		<DOType id="CURVE_SG" cdc="CURVE">
			<DA name="setCharact" fc="SG" bType="Enum" type="IdmtCurveKind" dchg="true"/>
		</DOType>
		<DOType id="SAV_mA" cdc="SAV">
			<DA name="instMag" fc="MX" bType="Struct" type="AnalogueValue_i"/>
			<DA name="q" fc="MX" bType="Quality" qchg="true"/>
			<DA name="sVC" fc="CF" bType="Struct" type="ScaledValueConfig_mA"/>
		</DOType>
		<DAType id="AnalogueValue_f">
			<BDA name="f" bType="FLOAT32"/>
		</DAType>
		<DAType id="AnalogueValue_i">
			<BDA name="i" bType="INT32"/>
		</DAType>
		<DAType id="ScaledValueConfig_mA">
			<BDA name="scaleFactor" bType="FLOAT32">
				<Val>0.001</Val>
			</BDA>
			<BDA name="offset" bType="FLOAT32">
				<Val>0</Val>
			</BDA>
		</DAType>
		<EnumType id="BehaviourModeKind">
			<EnumVal ord="1">on</EnumVal>
			<EnumVal ord="2">blocked</EnumVal>
			<EnumVal ord="3">test</EnumVal>
			<EnumVal ord="4">test/blocked</EnumVal>
			<EnumVal ord="5">off</EnumVal>
		</EnumType>
		<EnumType id="HealthKind">
			<EnumVal ord="1">Ok</EnumVal>
			<EnumVal ord="2">Warning</EnumVal>
			<EnumVal ord="3">Alarm</EnumVal>
		</EnumType>
		<EnumType id="CtlModelKind">
			<EnumVal ord="0">status-only</EnumVal>
			<EnumVal ord="1">direct-with-normal-security</EnumVal>
			<EnumVal ord="2">sbo-with-normal-security</EnumVal>
			<EnumVal ord="3">direct-with-enhanced-security</EnumVal>
			<EnumVal ord="4">sbo-with-enhanced-security</EnumVal>
		</EnumType>
		<EnumType id="FaultDirectionKind">
			<EnumVal ord="0">unknown</EnumVal>
			<EnumVal ord="1">forward</EnumVal>
			<EnumVal ord="2">backward</EnumVal>
			<EnumVal ord="3">both</EnumVal>
		</EnumType>
		<EnumType id="IdmtCurveKind">
			<EnumVal ord="1">short time inverse/AREVA</EnumVal>
			<EnumVal ord="2">standard inverse/IEC</EnumVal>
			<EnumVal ord="3">very inverse/IEC</EnumVal>
			<EnumVal ord="4">extremely inverse/IEC</EnumVal>
			<EnumVal ord="5">long time inverse/AREVA</EnumVal>
			<EnumVal ord="6">short time inverse/C02</EnumVal>
			<EnumVal ord="7">moderately inverse/ANSI/IEEE</EnumVal>
			<EnumVal ord="8">long time inverse/C02</EnumVal>
			<EnumVal ord="9">very inverse/ANSI/IEEE</EnumVal>
			<EnumVal ord="10">extremely inverse/ANSI/IEEE</EnumVal>
			<EnumVal ord="11">rectifier protection/RECT</EnumVal>
		</EnumType>
	</DataTypeTemplates>
</SCL>
