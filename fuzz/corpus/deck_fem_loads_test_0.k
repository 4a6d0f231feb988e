*KEYWORD
*TITLE
membrane, plate and a ball
*CONTROL_TERMINATION
0.1
*CONTROL_TIMESTEP
,0.8
*MAT_ELASTIC_TITLE
rubber sheet
1,1100,5e6,0.45
*MAT_RIGID
2,7800,2e11,0.3
1,0,7
*SECTION_SHELL_TITLE
membrane
$   SECID    ELFORM      SHRF       NIP     PROPT   QR/IRID     ICOMP     SETYP
         1         9       0.0         1
$      T1        T2        T3        T4      NLOC     MAREA      IDOF    EDGSET
     0.001
*SECTION_SHELL
2,2
0.005
*SECTION_SOLID
3
*PART
membrane
1,1,1
*PART
plate
2,2,2
*PART
ball
3,3,1
*NODE
