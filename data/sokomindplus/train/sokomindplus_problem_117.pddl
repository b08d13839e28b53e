(define (problem sokomindplus_problem)
  (:domain sokomindplus)
  (:objects
        r - robot
        b0 - obj
        b1 - obj
        b2 - obj
        b3 - obj
        b4 - obj
        b5 - obj
        b6 - obj
        b7 - obj
        b8 - obj
        b9 - obj
        b10 - obj
        b11 - obj
        b12 - obj
        b13 - obj
        b14 - obj
        b15 - obj
        p0 - pos
        p1 - pos
        p2 - pos
        p3 - pos
        p4 - pos
        p5 - pos
        p6 - pos
        p7 - pos
        p8 - pos
        p9 - pos
        p10 - pos
        p11 - pos
        p12 - pos
        p13 - pos
        p14 - pos
        p15 - pos
        p16 - pos
        p17 - pos
        p18 - pos
        p19 - pos
        p20 - pos
        p21 - pos
        p22 - pos
        p23 - pos
        p24 - pos
        p25 - pos
        p26 - pos
        p27 - pos
        p28 - pos
        p29 - pos
        p30 - pos
        p31 - pos
        p32 - pos
        p33 - pos
        p34 - pos
        p35 - pos
        p36 - pos
        p37 - pos
        p38 - pos
        p39 - pos
        p40 - pos
        p41 - pos
        p42 - pos
        p43 - pos
        p44 - pos
        p45 - pos
        p46 - pos
        p47 - pos
        p48 - pos
        p49 - pos
        p50 - pos
        p51 - pos
        p52 - pos
        p53 - pos
        p54 - pos
        p55 - pos
        p56 - pos
        p57 - pos
        p58 - pos
        p59 - pos
        p60 - pos
        p61 - pos
        p62 - pos
        p63 - pos
        p64 - pos
        p65 - pos
        p66 - pos
        p67 - pos
        p68 - pos
        p69 - pos
        p70 - pos
        p71 - pos
        p72 - pos
        p73 - pos
        p74 - pos
        p75 - pos
        p76 - pos
        p77 - pos
        p78 - pos
        p79 - pos
        p80 - pos
        p81 - pos
        p82 - pos
        p83 - pos
        p84 - pos
        p85 - pos
        p86 - pos
        p87 - pos
        p88 - pos
        p89 - pos
        p90 - pos
        p91 - pos
        p92 - pos
        p93 - pos
        p94 - pos
        p95 - pos
        p96 - pos
        p97 - pos
        p98 - pos
        p99 - pos
  )
  (:init
        (rAt r p49)
        (oAt b0 p98)
        (isBox b0)
        (oAt b1 p5)
        (isBox b1)
        (oAt b2 p2)
        (isBox b2)
        (oAt b3 p67)
        (isBox b3)
        (oAt b4 p82)
        (isBox b4)
        (oAt b5 p76)
        (isBox b5)
        (oAt b6 p54)
        (isBox b6)
        (oAt b7 p78)
        (isBox b7)
        (oAt b8 p46)
        (isBox b8)
        (oAt b9 p58)
        (isBox b9)
        (oAt b10 p44)
        (isBox b10)
        (oAt b11 p19)
        (isBox b11)
        (oAt b12 p12)
        (isBox b12)
        (oAt b13 p22)
        (isBox b13)
        (oAt b14 p27)
        (isBox b14)
        (oAt b15 p17)
        (isBox b15)
        (posEmpty p3)
        (posEmpty p4)
        (posEmpty p7)
        (posEmpty p8)
        (posEmpty p9)
        (posEmpty p10)
        (posEmpty p14)
        (posEmpty p15)
        (posEmpty p16)
        (posEmpty p18)
        (posEmpty p24)
        (posEmpty p25)
        (posEmpty p26)
        (posEmpty p28)
        (posEmpty p29)
        (posEmpty p30)
        (posEmpty p32)
        (posEmpty p33)
        (posEmpty p34)
        (posEmpty p36)
        (posEmpty p37)
        (posEmpty p38)
        (posEmpty p39)
        (posEmpty p40)
        (posEmpty p42)
        (posEmpty p43)
        (posEmpty p45)
        (posEmpty p47)
        (posEmpty p49)
        (posEmpty p51)
        (posEmpty p52)
        (posEmpty p56)
        (posEmpty p57)
        (posEmpty p60)
        (posEmpty p62)
        (posEmpty p63)
        (posEmpty p69)
        (posEmpty p71)
        (posEmpty p72)
        (posEmpty p73)
        (posEmpty p74)
        (posEmpty p75)
        (posEmpty p77)
        (posEmpty p79)
        (posEmpty p80)
        (posEmpty p81)
        (posEmpty p83)
        (posEmpty p84)
        (posEmpty p86)
        (posEmpty p87)
        (posEmpty p88)
        (posEmpty p90)
        (posEmpty p91)
        (posEmpty p92)
        (posEmpty p94)
        (posEmpty p96)
        (posEmpty p99)
        (downTo p12 p2)
        (upTo p2 p12)
        (rightTo p3 p2)
        (leftTo p2 p3)
        (leftTo p2 p3)
        (rightTo p3 p2)
        (rightTo p4 p3)
        (leftTo p3 p4)
        (downTo p14 p4)
        (upTo p4 p14)
        (leftTo p3 p4)
        (rightTo p4 p3)
        (rightTo p5 p4)
        (leftTo p4 p5)
        (downTo p15 p5)
        (upTo p5 p15)
        (leftTo p4 p5)
        (rightTo p5 p4)
        (downTo p17 p7)
        (upTo p7 p17)
        (rightTo p8 p7)
        (leftTo p7 p8)
        (downTo p18 p8)
        (upTo p8 p18)
        (leftTo p7 p8)
        (rightTo p8 p7)
        (rightTo p9 p8)
        (leftTo p8 p9)
        (downTo p19 p9)
        (upTo p9 p19)
        (leftTo p8 p9)
        (rightTo p9 p8)
        (upTo p2 p12)
        (downTo p12 p2)
        (downTo p22 p12)
        (upTo p12 p22)
        (upTo p4 p14)
        (downTo p14 p4)
        (downTo p24 p14)
        (upTo p14 p24)
        (rightTo p15 p14)
        (leftTo p14 p15)
        (upTo p5 p15)
        (downTo p15 p5)
        (downTo p25 p15)
        (upTo p15 p25)
        (leftTo p14 p15)
        (rightTo p15 p14)
        (rightTo p16 p15)
        (leftTo p15 p16)
        (downTo p26 p16)
        (upTo p16 p26)
        (leftTo p15 p16)
        (rightTo p16 p15)
        (rightTo p17 p16)
        (leftTo p16 p17)
        (upTo p7 p17)
        (downTo p17 p7)
        (downTo p27 p17)
        (upTo p17 p27)
        (leftTo p16 p17)
        (rightTo p17 p16)
        (rightTo p18 p17)
        (leftTo p17 p18)
        (upTo p8 p18)
        (downTo p18 p8)
        (downTo p28 p18)
        (upTo p18 p28)
        (leftTo p17 p18)
        (rightTo p18 p17)
        (rightTo p19 p18)
        (leftTo p18 p19)
        (upTo p9 p19)
        (downTo p19 p9)
        (downTo p29 p19)
        (upTo p19 p29)
        (leftTo p18 p19)
        (rightTo p19 p18)
        (upTo p12 p22)
        (downTo p22 p12)
        (downTo p32 p22)
        (upTo p22 p32)
        (upTo p14 p24)
        (downTo p24 p14)
        (downTo p34 p24)
        (upTo p24 p34)
        (rightTo p25 p24)
        (leftTo p24 p25)
        (upTo p15 p25)
        (downTo p25 p15)
        (leftTo p24 p25)
        (rightTo p25 p24)
        (rightTo p26 p25)
        (leftTo p25 p26)
        (upTo p16 p26)
        (downTo p26 p16)
        (downTo p36 p26)
        (upTo p26 p36)
        (leftTo p25 p26)
        (rightTo p26 p25)
        (rightTo p27 p26)
        (leftTo p26 p27)
        (upTo p17 p27)
        (downTo p27 p17)
        (downTo p37 p27)
        (upTo p27 p37)
        (leftTo p26 p27)
        (rightTo p27 p26)
        (rightTo p28 p27)
        (leftTo p27 p28)
        (upTo p18 p28)
        (downTo p28 p18)
        (downTo p38 p28)
        (upTo p28 p38)
        (leftTo p27 p28)
        (rightTo p28 p27)
        (rightTo p29 p28)
        (leftTo p28 p29)
        (upTo p19 p29)
        (downTo p29 p19)
        (downTo p39 p29)
        (upTo p29 p39)
        (leftTo p28 p29)
        (rightTo p29 p28)
        (downTo p40 p30)
        (upTo p30 p40)
        (upTo p22 p32)
        (downTo p32 p22)
        (downTo p42 p32)
        (upTo p32 p42)
        (rightTo p33 p32)
        (leftTo p32 p33)
        (downTo p43 p33)
        (upTo p33 p43)
        (leftTo p32 p33)
        (rightTo p33 p32)
        (rightTo p34 p33)
        (leftTo p33 p34)
        (upTo p24 p34)
        (downTo p34 p24)
        (downTo p44 p34)
        (upTo p34 p44)
        (leftTo p33 p34)
        (rightTo p34 p33)
        (upTo p26 p36)
        (downTo p36 p26)
        (downTo p46 p36)
        (upTo p36 p46)
        (rightTo p37 p36)
        (leftTo p36 p37)
        (upTo p27 p37)
        (downTo p37 p27)
        (downTo p47 p37)
        (upTo p37 p47)
        (leftTo p36 p37)
        (rightTo p37 p36)
        (rightTo p38 p37)
        (leftTo p37 p38)
        (upTo p28 p38)
        (downTo p38 p28)
        (leftTo p37 p38)
        (rightTo p38 p37)
        (rightTo p39 p38)
        (leftTo p38 p39)
        (upTo p29 p39)
        (downTo p39 p29)
        (downTo p49 p39)
        (upTo p39 p49)
        (leftTo p38 p39)
        (rightTo p39 p38)
        (upTo p30 p40)
        (downTo p40 p30)
        (upTo p32 p42)
        (downTo p42 p32)
        (downTo p52 p42)
        (upTo p42 p52)
        (rightTo p43 p42)
        (leftTo p42 p43)
        (upTo p33 p43)
        (downTo p43 p33)
        (leftTo p42 p43)
        (rightTo p43 p42)
        (rightTo p44 p43)
        (leftTo p43 p44)
        (upTo p34 p44)
        (downTo p44 p34)
        (downTo p54 p44)
        (upTo p44 p54)
        (leftTo p43 p44)
        (rightTo p44 p43)
        (rightTo p45 p44)
        (leftTo p44 p45)
        (leftTo p44 p45)
        (rightTo p45 p44)
        (rightTo p46 p45)
        (leftTo p45 p46)
        (upTo p36 p46)
        (downTo p46 p36)
        (downTo p56 p46)
        (upTo p46 p56)
        (leftTo p45 p46)
        (rightTo p46 p45)
        (rightTo p47 p46)
        (leftTo p46 p47)
        (upTo p37 p47)
        (downTo p47 p37)
        (downTo p57 p47)
        (upTo p47 p57)
        (leftTo p46 p47)
        (rightTo p47 p46)
        (upTo p39 p49)
        (downTo p49 p39)
        (rightTo p52 p51)
        (leftTo p51 p52)
        (upTo p42 p52)
        (downTo p52 p42)
        (downTo p62 p52)
        (upTo p52 p62)
        (leftTo p51 p52)
        (rightTo p52 p51)
        (upTo p44 p54)
        (downTo p54 p44)
        (upTo p46 p56)
        (downTo p56 p46)
        (rightTo p57 p56)
        (leftTo p56 p57)
        (upTo p47 p57)
        (downTo p57 p47)
        (downTo p67 p57)
        (upTo p57 p67)
        (leftTo p56 p57)
        (rightTo p57 p56)
        (rightTo p58 p57)
        (leftTo p57 p58)
        (leftTo p57 p58)
        (rightTo p58 p57)
        (upTo p52 p62)
        (downTo p62 p52)
        (downTo p72 p62)
        (upTo p62 p72)
        (rightTo p63 p62)
        (leftTo p62 p63)
        (downTo p73 p63)
        (upTo p63 p73)
        (leftTo p62 p63)
        (rightTo p63 p62)
        (upTo p57 p67)
        (downTo p67 p57)
        (downTo p77 p67)
        (upTo p67 p77)
        (downTo p79 p69)
        (upTo p69 p79)
        (downTo p81 p71)
        (upTo p71 p81)
        (rightTo p72 p71)
        (leftTo p71 p72)
        (upTo p62 p72)
        (downTo p72 p62)
        (downTo p82 p72)
        (upTo p72 p82)
        (leftTo p71 p72)
        (rightTo p72 p71)
        (rightTo p73 p72)
        (leftTo p72 p73)
        (upTo p63 p73)
        (downTo p73 p63)
        (downTo p83 p73)
        (upTo p73 p83)
        (leftTo p72 p73)
        (rightTo p73 p72)
        (rightTo p74 p73)
        (leftTo p73 p74)
        (downTo p84 p74)
        (upTo p74 p84)
        (leftTo p73 p74)
        (rightTo p74 p73)
        (rightTo p75 p74)
        (leftTo p74 p75)
        (leftTo p74 p75)
        (rightTo p75 p74)
        (rightTo p76 p75)
        (leftTo p75 p76)
        (downTo p86 p76)
        (upTo p76 p86)
        (leftTo p75 p76)
        (rightTo p76 p75)
        (rightTo p77 p76)
        (leftTo p76 p77)
        (upTo p67 p77)
        (downTo p77 p67)
        (downTo p87 p77)
        (upTo p77 p87)
        (leftTo p76 p77)
        (rightTo p77 p76)
        (rightTo p78 p77)
        (leftTo p77 p78)
        (downTo p88 p78)
        (upTo p78 p88)
        (leftTo p77 p78)
        (rightTo p78 p77)
        (rightTo p79 p78)
        (leftTo p78 p79)
        (upTo p69 p79)
        (downTo p79 p69)
        (leftTo p78 p79)
        (rightTo p79 p78)
        (downTo p90 p80)
        (upTo p80 p90)
        (rightTo p81 p80)
        (leftTo p80 p81)
        (upTo p71 p81)
        (downTo p81 p71)
        (downTo p91 p81)
        (upTo p81 p91)
        (leftTo p80 p81)
        (rightTo p81 p80)
        (rightTo p82 p81)
        (leftTo p81 p82)
        (upTo p72 p82)
        (downTo p82 p72)
        (downTo p92 p82)
        (upTo p82 p92)
        (leftTo p81 p82)
        (rightTo p82 p81)
        (rightTo p83 p82)
        (leftTo p82 p83)
        (upTo p73 p83)
        (downTo p83 p73)
        (leftTo p82 p83)
        (rightTo p83 p82)
        (rightTo p84 p83)
        (leftTo p83 p84)
        (upTo p74 p84)
        (downTo p84 p74)
        (downTo p94 p84)
        (upTo p84 p94)
        (leftTo p83 p84)
        (rightTo p84 p83)
        (upTo p76 p86)
        (downTo p86 p76)
        (downTo p96 p86)
        (upTo p86 p96)
        (rightTo p87 p86)
        (leftTo p86 p87)
        (upTo p77 p87)
        (downTo p87 p77)
        (leftTo p86 p87)
        (rightTo p87 p86)
        (rightTo p88 p87)
        (leftTo p87 p88)
        (upTo p78 p88)
        (downTo p88 p78)
        (downTo p98 p88)
        (upTo p88 p98)
        (leftTo p87 p88)
        (rightTo p88 p87)
        (upTo p80 p90)
        (downTo p90 p80)
        (rightTo p91 p90)
        (leftTo p90 p91)
        (upTo p81 p91)
        (downTo p91 p81)
        (leftTo p90 p91)
        (rightTo p91 p90)
        (rightTo p92 p91)
        (leftTo p91 p92)
        (upTo p82 p92)
        (downTo p92 p82)
        (leftTo p91 p92)
        (rightTo p92 p91)
        (upTo p84 p94)
        (downTo p94 p84)
        (upTo p86 p96)
        (downTo p96 p86)
        (upTo p88 p98)
        (downTo p98 p88)
        (rightTo p99 p98)
        (leftTo p98 p99)
        (leftTo p98 p99)
        (rightTo p99 p98)
  )
  (:goal
        (and
          (oAt b8 p4)
        )
  )
)
