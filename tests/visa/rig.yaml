# Written by tests/visa/make_rig.py: pyvisa-sim instruments for test_visa.py. Do not edit by hand.
spec: '1.1'
devices:
  generator:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: SYST:ERR?
        default: +0,"No error"
        command_error: -222,"Data out of range"
    dialogues:
    - q: '*IDN?'
      r: HEWLETT-PACKARD,33120A,0,8.0-5.0-1.0
    - q: '*CLS'
    - q: VOLT:UNIT VPP
    - q: VOLT MIN
    - q: '*TRG'
    - q: APPL:DC DEF,DEF,0
    properties:
      load:
        default: '50'
        setter:
          q: OUTP:LOAD {:s}
        getter:
          q: OUTP:LOAD?
          r: '{}'
        specs:
          type: str
          valid:
          - '50'
          - INF
      shape:
        default: SIN
        setter:
          q: FUNC:SHAP {:s}
        getter:
          q: FUNC:SHAP?
          r: '{}'
        specs:
          type: str
          valid:
          - SIN
          - SQU
          - TRI
      frequency:
        default: 1000.0
        setter:
          q: FREQ {:E}
        getter:
          q: FREQ?
          r: '{}'
        specs:
          type: float
          min: 0.0001
          max: 15000000.0
      trigger_source:
        default: IMM
        setter:
          q: TRIG:SOUR {:s}
        getter:
          q: TRIG:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - IMM
          - EXT
          - BUS
      burst_source:
        default: INT
        setter:
          q: BM:SOUR {:s}
        getter:
          q: BM:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - INT
          - EXT
      burst_cycles:
        default: 1
        setter:
          q: BM:NCYC {:d}
        getter:
          q: BM:NCYC?
          r: '{}'
        specs:
          type: int
          min: 1
          max: 50000
      burst_phase:
        default: 0
        setter:
          q: BM:PHAS {:d}
        getter:
          q: BM:PHAS?
          r: '{}'
        specs:
          type: int
          min: -360
          max: 360
      burst_state:
        default: 'OFF'
        setter:
          q: BM:STAT {:s}
        getter:
          q: BM:STAT?
          r: '{}'
        specs:
          type: str
          valid:
          - 'ON'
          - 'OFF'
      offset:
        default: 0
        setter:
          q: VOLT:OFFS {:d}
        getter:
          q: VOLT:OFFS?
          r: '{}'
        specs:
          type: int
          min: -5
          max: 5
      amplitude:
        default: 0.1
        setter:
          q: VOLT {:E}
        getter:
          q: VOLT?
          r: '{}'
        specs:
          type: float
          min: 0.05
          max: 10.0
  generator_33220a:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: SYST:ERR?
        default: +0,"No error"
        command_error: -222,"Data out of range"
    dialogues:
    - q: '*IDN?'
      r: Agilent Technologies,33220A,MY44000000,2.02-2.02-22-2
    - q: '*CLS'
    - q: VOLT:UNIT VPP
    - q: VOLT MIN
    - q: '*TRG'
    - q: APPL:DC DEF,DEF,0
    properties:
      load:
        default: '50'
        setter:
          q: OUTP:LOAD {:s}
        getter:
          q: OUTP:LOAD?
          r: '{}'
        specs:
          type: str
          valid:
          - '50'
          - INF
      shape:
        default: SIN
        setter:
          q: FUNC:SHAP {:s}
        getter:
          q: FUNC:SHAP?
          r: '{}'
        specs:
          type: str
          valid:
          - SIN
          - SQU
          - TRI
      frequency:
        default: 1000.0
        setter:
          q: FREQ {:E}
        getter:
          q: FREQ?
          r: '{}'
        specs:
          type: float
          min: 0.0001
          max: 15000000.0
      trigger_source:
        default: IMM
        setter:
          q: TRIG:SOUR {:s}
        getter:
          q: TRIG:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - IMM
          - EXT
          - BUS
      burst_source:
        default: INT
        setter:
          q: BM:SOUR {:s}
        getter:
          q: BM:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - INT
          - EXT
      burst_cycles:
        default: 1
        setter:
          q: BM:NCYC {:d}
        getter:
          q: BM:NCYC?
          r: '{}'
        specs:
          type: int
          min: 1
          max: 50000
      burst_phase:
        default: 0
        setter:
          q: BM:PHAS {:d}
        getter:
          q: BM:PHAS?
          r: '{}'
        specs:
          type: int
          min: -360
          max: 360
      burst_state:
        default: 'OFF'
        setter:
          q: BM:STAT {:s}
        getter:
          q: BM:STAT?
          r: '{}'
        specs:
          type: str
          valid:
          - 'ON'
          - 'OFF'
      offset:
        default: 0
        setter:
          q: VOLT:OFFS {:d}
        getter:
          q: VOLT:OFFS?
          r: '{}'
        specs:
          type: int
          min: -5
          max: 5
      amplitude:
        default: 0.1
        setter:
          q: VOLT {:E}
        getter:
          q: VOLT?
          r: '{}'
        specs:
          type: float
          min: 0.05
          max: 10.0
  generator_mute:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: SYST:ERR?
        default: +0,"No error"
        command_error: -222,"Data out of range"
    dialogues:
    - q: '*IDN?'
    - q: '*CLS'
    - q: VOLT:UNIT VPP
    - q: VOLT MIN
    - q: '*TRG'
    - q: APPL:DC DEF,DEF,0
    properties:
      load:
        default: '50'
        setter:
          q: OUTP:LOAD {:s}
        getter:
          q: OUTP:LOAD?
          r: '{}'
        specs:
          type: str
          valid:
          - '50'
          - INF
      shape:
        default: SIN
        setter:
          q: FUNC:SHAP {:s}
        getter:
          q: FUNC:SHAP?
          r: '{}'
        specs:
          type: str
          valid:
          - SIN
          - SQU
          - TRI
      frequency:
        default: 1000.0
        setter:
          q: FREQ {:E}
        getter:
          q: FREQ?
          r: '{}'
        specs:
          type: float
          min: 0.0001
          max: 15000000.0
      trigger_source:
        default: IMM
        setter:
          q: TRIG:SOUR {:s}
        getter:
          q: TRIG:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - IMM
          - EXT
          - BUS
      burst_source:
        default: INT
        setter:
          q: BM:SOUR {:s}
        getter:
          q: BM:SOUR?
          r: '{}'
        specs:
          type: str
          valid:
          - INT
          - EXT
      burst_cycles:
        default: 1
        setter:
          q: BM:NCYC {:d}
        getter:
          q: BM:NCYC?
          r: '{}'
        specs:
          type: int
          min: 1
          max: 50000
      burst_phase:
        default: 0
        setter:
          q: BM:PHAS {:d}
        getter:
          q: BM:PHAS?
          r: '{}'
        specs:
          type: int
          min: -360
          max: 360
      burst_state:
        default: 'OFF'
        setter:
          q: BM:STAT {:s}
        getter:
          q: BM:STAT?
          r: '{}'
        specs:
          type: str
          valid:
          - 'ON'
          - 'OFF'
      offset:
        default: 0
        setter:
          q: VOLT:OFFS {:d}
        getter:
          q: VOLT:OFFS?
          r: '{}'
        specs:
          type: int
          min: -5
          max: 5
      amplitude:
        default: 0.1
        setter:
          q: VOLT {:E}
        getter:
          q: VOLT?
          r: '{}'
        specs:
          type: float
          min: 0.05
          max: 10.0
  scope:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: :SYSTem:ERRor?
        default: +0,"No error"
        command_error: -224,"Illegal parameter value"
    dialogues:
    - q: '*IDN?'
      r: KEYSIGHT TECHNOLOGIES,DSOX3024T,MY00000001,07.50.2021102830
    - q: '*CLS'
    - q: :STOP
    - q: :TIMebase:MODE MAIN
    - q: :TIMebase:REFerence LEFT
    - q: :TIMebase:RANGe 6.000000E-04
    - q: :TIMebase:POSition 0
    - q: :ACQuire:TYPE NORMal
    - q: :TRIGger:MODE EDGE
    - q: :TRIGger:SWEep NORMal
    - q: :TRIGger:EDGE:SOURce EXTernal
    - q: :TRIGger:EDGE:SLOPe POSitive
    - q: :TRIGger:EDGE:LEVel 1.0000E+00
    - q: :CHANnel1:DISPlay 1
    - q: :CHANnel1:COUPling DC
    - q: :CHANnel1:SCALe 2.0000E-01
    - q: :CHANnel1:OFFSet 0
    - q: :WAVeform:FORMat BYTE
    - q: :WAVeform:UNSigned 1
    - q: :WAVeform:POINts:MODE RAW
    - q: :WAVeform:POINts 1200
    - q: :SINGle
    - q: :WAVeform:SOURce CHANnel1
    - q: :OPERegister:CONDition?
      r: '+0'
    - q: :WAVeform:PREamble?
      r: +0,+0,+1200,+1,+5.00000000E-07,+0.00000000E+00,+0,+1.20000000E-02,+0.00000000E+00,+64
    - q: :WAVeform:DATA?
      r: "#41200@@@@@@@@@@@@@@@@@@AAAAAAAAAAA@@@@@@????????@@AABCCCDCCCBBBAAA@@@????>>>>>?@@ABCDDDDCCBBAA@@???>>>>==>>>?@ABBCCCCBBAA@@???>>>===>>?ABDEFFFEDCCBAA@@?>>===<<<<=>@ACEEFEEDCBBA@@?>>==<<<<<=>@BDFGGFEDDCBA@@?>>==<<;;;;=?BDGHHHGEEDCBA@?>==<<;::::;=?BEGHHGFEDCBA@?>>=<;;::::;=@DGJJJIGFEDCB@?>=<<;:99888:<@DGIIIGFEDCBA@?>=<;::9989;>CGKMMLJHGFDCA@?=<;:98877678<@DHIJIGFEDCA@?>=<;::99889=BHNQQPNLJHFECA?><;98765443459=AEGHGFEDCBA@?>=<;;:999;?GOVYYVTROLJGEB@=;9754210/../147:<>?????>>===<<<;;;<@IUajmjgc_[WSNJFB=:63/-*(&%&*/59<<:9877665678:<==>===<>DO^lttplgb^XSNIC>951-)&$!\
        \ #(/6:;:8765456:=ACDCBA@?>=<;::<ESblokgb]YTOIE@;73/+(&#\" \x1F #)/58887776666666777889<BN]luwtplhd_ZUPKFA<830,)&$\"\
        !\"'.6;>>>>AEJOQQNKIFCA><:764210014:CNX_a^ZWSOKGC?<8520-+)(')+/3688766655555679;=???@@BEKRX\\\\ZXVSQOLJGEB@=;9764322358;=>>>?@CEHIIHFDCA?><;:98766667899:::;;<>?ABBBAA@@??>>>==>?ACEGGGFEDCCBA@@?>>==<<;;;:;<=?ABCCBBAA@@??>>>=======>?ABCDDDCCBBAA@@???>>>=====>@ACDEEEDCCBBA@@@??>>====<<<==>?@ABBBBAA@@@????>>>>>>>?@ACDEEEDDCCBBAA@@???>>=======>?@ABBBBBAAA@@@???>>>>>=>>>?@ABBBBBBAAA@@@????>>>>>>>?@ABCCCCCCBBAA@@@????>>>>===>>?@@AABBAAA@@@@?????>>>>>??@ABBCCCBBBAAA@@@????>>>>>>>?@@ABBBBBBAAA@@@@????>>>>>>>??@AAAAAAAA@@@@@?????>>>???@"
  scope_short_block:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: :SYSTem:ERRor?
        default: +0,"No error"
        command_error: -224,"Illegal parameter value"
    dialogues:
    - q: '*IDN?'
      r: KEYSIGHT TECHNOLOGIES,DSOX3024T,MY00000001,07.50.2021102830
    - q: '*CLS'
    - q: :STOP
    - q: :TIMebase:MODE MAIN
    - q: :TIMebase:REFerence LEFT
    - q: :TIMebase:RANGe 6.000000E-04
    - q: :TIMebase:POSition 0
    - q: :ACQuire:TYPE NORMal
    - q: :TRIGger:MODE EDGE
    - q: :TRIGger:SWEep NORMal
    - q: :TRIGger:EDGE:SOURce EXTernal
    - q: :TRIGger:EDGE:SLOPe POSitive
    - q: :TRIGger:EDGE:LEVel 1.0000E+00
    - q: :CHANnel1:DISPlay 1
    - q: :CHANnel1:COUPling DC
    - q: :CHANnel1:SCALe 2.0000E-01
    - q: :CHANnel1:OFFSet 0
    - q: :WAVeform:FORMat BYTE
    - q: :WAVeform:UNSigned 1
    - q: :WAVeform:POINts:MODE RAW
    - q: :WAVeform:POINts 1200
    - q: :SINGle
    - q: :WAVeform:SOURce CHANnel1
    - q: :OPERegister:CONDition?
      r: '+0'
    - q: :WAVeform:PREamble?
      r: +0,+0,+1200,+1,+5.00000000E-07,+0.00000000E+00,+0,+1.20000000E-02,+0.00000000E+00,+64
    - q: :WAVeform:DATA?
      r: '#41200@@@@@@@@@@@@@@@@@@AAAAAAAAAAA@@@@@@????????@@AABCCCDCCCBBBAAA@@@????>>>>>?@@ABCDDDDCCBBAA@@???>>>>==>>>?@ABBCCCCBBAA@@???>>>===>>?ABDEFFFEDCCBAA@@?>>===<<<<=>@ACEEFEEDCBBA@@?>>==<<<<<=>@BDFGGFEDDCBA@@?>>==<<;;;;=?BDGHHHGEEDCBA@?>==<<;::::;=?BEGHHGFEDCBA@?>>=<;;::::;=@DGJJJIGFEDCB@?>=<<;:99888:<@DGIIIGFEDCBA@?>=<;::9989;>CGKMMLJHGFDCA@?=<;:98877678<@DHIJIGFEDCA@?>=<;::99889=BHNQQPNLJHFECA?><;98765443459=AEGHGFEDCBA@?>=<;;:999;?GOVYYVTROLJGEB@=;9754210/../147:<>?????>>===<<<;;;<@IUajmjgc_[WSNJFB=:63/-*(&%&*/59<<:9877665678:<==>===<>DO^lttplgb^XSNIC>951-)&$!
        #(/6:;:8765456:=ACDCBA@?>=<;::<ESblokg'
  scope_corrupt_block:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: :SYSTem:ERRor?
        default: +0,"No error"
        command_error: -224,"Illegal parameter value"
    dialogues:
    - q: '*IDN?'
      r: KEYSIGHT TECHNOLOGIES,DSOX3024T,MY00000001,07.50.2021102830
    - q: '*CLS'
    - q: :STOP
    - q: :TIMebase:MODE MAIN
    - q: :TIMebase:REFerence LEFT
    - q: :TIMebase:RANGe 6.000000E-04
    - q: :TIMebase:POSition 0
    - q: :ACQuire:TYPE NORMal
    - q: :TRIGger:MODE EDGE
    - q: :TRIGger:SWEep NORMal
    - q: :TRIGger:EDGE:SOURce EXTernal
    - q: :TRIGger:EDGE:SLOPe POSitive
    - q: :TRIGger:EDGE:LEVel 1.0000E+00
    - q: :CHANnel1:DISPlay 1
    - q: :CHANnel1:COUPling DC
    - q: :CHANnel1:SCALe 2.0000E-01
    - q: :CHANnel1:OFFSet 0
    - q: :WAVeform:FORMat BYTE
    - q: :WAVeform:UNSigned 1
    - q: :WAVeform:POINts:MODE RAW
    - q: :WAVeform:POINts 1200
    - q: :SINGle
    - q: :WAVeform:SOURce CHANnel1
    - q: :OPERegister:CONDition?
      r: '+0'
    - q: :WAVeform:PREamble?
      r: +0,+0,+1200,+1,+5.00000000E-07,+0.00000000E+00,+0,+1.20000000E-02,+0.00000000E+00,+64
    - q: :WAVeform:DATA?
      r: ERR @@@@@@@@@@@@@@@@@@AA
  scope_never_triggered:
    eom:
      GPIB INSTR:
        q: '

          '
        r: '

          '
      USB INSTR:
        q: '

          '
        r: '

          '
      TCPIP INSTR:
        q: '

          '
        r: '

          '
    error:
      error_queue:
      - q: :SYSTem:ERRor?
        default: +0,"No error"
        command_error: -224,"Illegal parameter value"
    dialogues:
    - q: '*IDN?'
      r: KEYSIGHT TECHNOLOGIES,DSOX3024T,MY00000001,07.50.2021102830
    - q: '*CLS'
    - q: :STOP
    - q: :TIMebase:MODE MAIN
    - q: :TIMebase:REFerence LEFT
    - q: :TIMebase:RANGe 6.000000E-04
    - q: :TIMebase:POSition 0
    - q: :ACQuire:TYPE NORMal
    - q: :TRIGger:MODE EDGE
    - q: :TRIGger:SWEep NORMal
    - q: :TRIGger:EDGE:SOURce EXTernal
    - q: :TRIGger:EDGE:SLOPe POSitive
    - q: :TRIGger:EDGE:LEVel 1.0000E+00
    - q: :CHANnel1:DISPlay 1
    - q: :CHANnel1:COUPling DC
    - q: :CHANnel1:SCALe 2.0000E-01
    - q: :CHANnel1:OFFSet 0
    - q: :WAVeform:FORMat BYTE
    - q: :WAVeform:UNSigned 1
    - q: :WAVeform:POINts:MODE RAW
    - q: :WAVeform:POINts 1200
    - q: :SINGle
    - q: :WAVeform:SOURce CHANnel1
    - q: :OPERegister:CONDition?
      r: '+8'
    - q: :WAVeform:PREamble?
      r: +0,+0,+1200,+1,+5.00000000E-07,+0.00000000E+00,+0,+1.20000000E-02,+0.00000000E+00,+64
    - q: :WAVeform:DATA?
      r: "#41200@@@@@@@@@@@@@@@@@@AAAAAAAAAAA@@@@@@????????@@AABCCCDCCCBBBAAA@@@????>>>>>?@@ABCDDDDCCBBAA@@???>>>>==>>>?@ABBCCCCBBAA@@???>>>===>>?ABDEFFFEDCCBAA@@?>>===<<<<=>@ACEEFEEDCBBA@@?>>==<<<<<=>@BDFGGFEDDCBA@@?>>==<<;;;;=?BDGHHHGEEDCBA@?>==<<;::::;=?BEGHHGFEDCBA@?>>=<;;::::;=@DGJJJIGFEDCB@?>=<<;:99888:<@DGIIIGFEDCBA@?>=<;::9989;>CGKMMLJHGFDCA@?=<;:98877678<@DHIJIGFEDCA@?>=<;::99889=BHNQQPNLJHFECA?><;98765443459=AEGHGFEDCBA@?>=<;;:999;?GOVYYVTROLJGEB@=;9754210/../147:<>?????>>===<<<;;;<@IUajmjgc_[WSNJFB=:63/-*(&%&*/59<<:9877665678:<==>===<>DO^lttplgb^XSNIC>951-)&$!\
        \ #(/6:;:8765456:=ACDCBA@?>=<;::<ESblokgb]YTOIE@;73/+(&#\" \x1F #)/58887776666666777889<BN]luwtplhd_ZUPKFA<830,)&$\"\
        !\"'.6;>>>>AEJOQQNKIFCA><:764210014:CNX_a^ZWSOKGC?<8520-+)(')+/3688766655555679;=???@@BEKRX\\\\ZXVSQOLJGEB@=;9764322358;=>>>?@CEHIIHFDCA?><;:98766667899:::;;<>?ABBBAA@@??>>>==>?ACEGGGFEDCCBA@@?>>==<<;;;:;<=?ABCCBBAA@@??>>>=======>?ABCDDDCCBBAA@@???>>>=====>@ACDEEEDCCBBA@@@??>>====<<<==>?@ABBBBAA@@@????>>>>>>>?@ACDEEEDDCCBBAA@@???>>=======>?@ABBBBBAAA@@@???>>>>>=>>>?@ABBBBBBAAA@@@????>>>>>>>?@ABCCCCCCBBAA@@@????>>>>===>>?@@AABBAAA@@@@?????>>>>>??@ABBCCCBBBAAA@@@????>>>>>>>?@@ABBBBBBAAA@@@@????>>>>>>>??@AAAAAAAA@@@@@?????>>>???@"
resources:
  GPIB0::10::INSTR:
    device: generator
  GPIB0::11::INSTR:
    device: generator_33220a
  GPIB0::12::INSTR:
    device: generator_mute
  USB0::0x2A8D::0x1766::MY00000001::INSTR:
    device: scope
  USB0::0x2A8D::0x1766::MY00000002::INSTR:
    device: scope_short_block
  USB0::0x2A8D::0x1766::MY00000003::INSTR:
    device: scope_corrupt_block
  USB0::0x2A8D::0x1766::MY00000004::INSTR:
    device: scope_never_triggered
