begin_version
3
end_version
begin_metric
0
end_metric
11
begin_variable
var0
-1
15
Atom at(truck-2, city-loc-1)
Atom at(truck-2, city-loc-10)
Atom at(truck-2, city-loc-11)
Atom at(truck-2, city-loc-12)
Atom at(truck-2, city-loc-13)
Atom at(truck-2, city-loc-14)
Atom at(truck-2, city-loc-15)
Atom at(truck-2, city-loc-2)
Atom at(truck-2, city-loc-3)
Atom at(truck-2, city-loc-4)
Atom at(truck-2, city-loc-5)
Atom at(truck-2, city-loc-6)
Atom at(truck-2, city-loc-7)
Atom at(truck-2, city-loc-8)
Atom at(truck-2, city-loc-9)
end_variable
begin_variable
var1
-1
15
Atom at(truck-1, city-loc-1)
Atom at(truck-1, city-loc-10)
Atom at(truck-1, city-loc-11)
Atom at(truck-1, city-loc-12)
Atom at(truck-1, city-loc-13)
Atom at(truck-1, city-loc-14)
Atom at(truck-1, city-loc-15)
Atom at(truck-1, city-loc-2)
Atom at(truck-1, city-loc-3)
Atom at(truck-1, city-loc-4)
Atom at(truck-1, city-loc-5)
Atom at(truck-1, city-loc-6)
Atom at(truck-1, city-loc-7)
Atom at(truck-1, city-loc-8)
Atom at(truck-1, city-loc-9)
end_variable
begin_variable
var2
-1
17
Atom at(package-1, city-loc-1)
Atom at(package-1, city-loc-10)
Atom at(package-1, city-loc-11)
Atom at(package-1, city-loc-12)
Atom at(package-1, city-loc-13)
Atom at(package-1, city-loc-14)
Atom at(package-1, city-loc-15)
Atom at(package-1, city-loc-2)
Atom at(package-1, city-loc-3)
Atom at(package-1, city-loc-4)
Atom at(package-1, city-loc-5)
Atom at(package-1, city-loc-6)
Atom at(package-1, city-loc-7)
Atom at(package-1, city-loc-8)
Atom at(package-1, city-loc-9)
Atom in(package-1, truck-1)
Atom in(package-1, truck-2)
end_variable
begin_variable
var3
-1
17
Atom at(package-2, city-loc-1)
Atom at(package-2, city-loc-10)
Atom at(package-2, city-loc-11)
Atom at(package-2, city-loc-12)
Atom at(package-2, city-loc-13)
Atom at(package-2, city-loc-14)
Atom at(package-2, city-loc-15)
Atom at(package-2, city-loc-2)
Atom at(package-2, city-loc-3)
Atom at(package-2, city-loc-4)
Atom at(package-2, city-loc-5)
Atom at(package-2, city-loc-6)
Atom at(package-2, city-loc-7)
Atom at(package-2, city-loc-8)
Atom at(package-2, city-loc-9)
Atom in(package-2, truck-1)
Atom in(package-2, truck-2)
end_variable
begin_variable
var4
-1
17
Atom at(package-3, city-loc-1)
Atom at(package-3, city-loc-10)
Atom at(package-3, city-loc-11)
Atom at(package-3, city-loc-12)
Atom at(package-3, city-loc-13)
Atom at(package-3, city-loc-14)
Atom at(package-3, city-loc-15)
Atom at(package-3, city-loc-2)
Atom at(package-3, city-loc-3)
Atom at(package-3, city-loc-4)
Atom at(package-3, city-loc-5)
Atom at(package-3, city-loc-6)
Atom at(package-3, city-loc-7)
Atom at(package-3, city-loc-8)
Atom at(package-3, city-loc-9)
Atom in(package-3, truck-1)
Atom in(package-3, truck-2)
end_variable
begin_variable
var5
-1
17
Atom at(package-4, city-loc-1)
Atom at(package-4, city-loc-10)
Atom at(package-4, city-loc-11)
Atom at(package-4, city-loc-12)
Atom at(package-4, city-loc-13)
Atom at(package-4, city-loc-14)
Atom at(package-4, city-loc-15)
Atom at(package-4, city-loc-2)
Atom at(package-4, city-loc-3)
Atom at(package-4, city-loc-4)
Atom at(package-4, city-loc-5)
Atom at(package-4, city-loc-6)
Atom at(package-4, city-loc-7)
Atom at(package-4, city-loc-8)
Atom at(package-4, city-loc-9)
Atom in(package-4, truck-1)
Atom in(package-4, truck-2)
end_variable
begin_variable
var6
-1
17
Atom at(package-5, city-loc-1)
Atom at(package-5, city-loc-10)
Atom at(package-5, city-loc-11)
Atom at(package-5, city-loc-12)
Atom at(package-5, city-loc-13)
Atom at(package-5, city-loc-14)
Atom at(package-5, city-loc-15)
Atom at(package-5, city-loc-2)
Atom at(package-5, city-loc-3)
Atom at(package-5, city-loc-4)
Atom at(package-5, city-loc-5)
Atom at(package-5, city-loc-6)
Atom at(package-5, city-loc-7)
Atom at(package-5, city-loc-8)
Atom at(package-5, city-loc-9)
Atom in(package-5, truck-1)
Atom in(package-5, truck-2)
end_variable
begin_variable
var7
-1
5
Atom capacity(truck-1, capacity-0)
Atom capacity(truck-1, capacity-1)
Atom capacity(truck-1, capacity-2)
Atom capacity(truck-1, capacity-3)
Atom capacity(truck-1, capacity-4)
end_variable
begin_variable
var8
-1
5
Atom capacity(truck-2, capacity-0)
Atom capacity(truck-2, capacity-1)
Atom capacity(truck-2, capacity-2)
Atom capacity(truck-2, capacity-3)
Atom capacity(truck-2, capacity-4)
end_variable
begin_variable
var9
-1
17
Atom at(package-6, city-loc-1)
Atom at(package-6, city-loc-10)
Atom at(package-6, city-loc-11)
Atom at(package-6, city-loc-12)
Atom at(package-6, city-loc-13)
Atom at(package-6, city-loc-14)
Atom at(package-6, city-loc-15)
Atom at(package-6, city-loc-2)
Atom at(package-6, city-loc-3)
Atom at(package-6, city-loc-4)
Atom at(package-6, city-loc-5)
Atom at(package-6, city-loc-6)
Atom at(package-6, city-loc-7)
Atom at(package-6, city-loc-8)
Atom at(package-6, city-loc-9)
Atom in(package-6, truck-1)
Atom in(package-6, truck-2)
end_variable
begin_variable
var10
-1
2
Atom goal0()
NegatedAtom goal0()
end_variable
0
begin_state
10
3
1
2
10
14
11
3
2
9
1
end_state
begin_goal
1
10 0
end_goal
1573
begin_operator
drive truck-1 city-loc-1 city-loc-4
0
1
0 1 0 9
1
end_operator
begin_operator
drive truck-1 city-loc-10 city-loc-15
0
1
0 1 1 6
1
end_operator
begin_operator
drive truck-1 city-loc-10 city-loc-3
0
1
0 1 1 8
1
end_operator
begin_operator
drive truck-1 city-loc-11 city-loc-15
0
1
0 1 2 6
1
end_operator
begin_operator
drive truck-1 city-loc-11 city-loc-6
0
1
0 1 2 11
1
end_operator
begin_operator
drive truck-1 city-loc-12 city-loc-2
0
1
0 1 3 7
1
end_operator
begin_operator
drive truck-1 city-loc-12 city-loc-4
0
1
0 1 3 9
1
end_operator
begin_operator
drive truck-1 city-loc-12 city-loc-5
0
1
0 1 3 10
1
end_operator
begin_operator
drive truck-1 city-loc-12 city-loc-7
0
1
0 1 3 12
1
end_operator
begin_operator
drive truck-1 city-loc-13 city-loc-14
0
1
0 1 4 5
1
end_operator
begin_operator
drive truck-1 city-loc-13 city-loc-15
0
1
0 1 4 6
1
end_operator
begin_operator
drive truck-1 city-loc-13 city-loc-2
0
1
0 1 4 7
1
end_operator
begin_operator
drive truck-1 city-loc-13 city-loc-5
0
1
0 1 4 10
1
end_operator
begin_operator
drive truck-1 city-loc-13 city-loc-6
0
1
0 1 4 11
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-13
0
1
0 1 5 4
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-15
0
1
0 1 5 6
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-2
0
1
0 1 5 7
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-3
0
1
0 1 5 8
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-5
0
1
0 1 5 10
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-6
0
1
0 1 5 11
1
end_operator
begin_operator
drive truck-1 city-loc-14 city-loc-7
0
1
0 1 5 12
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-10
0
1
0 1 6 1
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-11
0
1
0 1 6 2
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-13
0
1
0 1 6 4
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-14
0
1
0 1 6 5
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-3
0
1
0 1 6 8
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-5
0
1
0 1 6 10
1
end_operator
begin_operator
drive truck-1 city-loc-15 city-loc-6
0
1
0 1 6 11
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-12
0
1
0 1 7 3
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-13
0
1
0 1 7 4
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-14
0
1
0 1 7 5
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-4
0
1
0 1 7 9
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-5
0
1
0 1 7 10
1
end_operator
begin_operator
drive truck-1 city-loc-2 city-loc-7
0
1
0 1 7 12
1
end_operator
begin_operator
drive truck-1 city-loc-3 city-loc-10
0
1
0 1 8 1
1
end_operator
begin_operator
drive truck-1 city-loc-3 city-loc-14
0
1
0 1 8 5
1
end_operator
begin_operator
drive truck-1 city-loc-3 city-loc-15
0
1
0 1 8 6
1
end_operator
begin_operator
drive truck-1 city-loc-3 city-loc-5
0
1
0 1 8 10
1
end_operator
begin_operator
drive truck-1 city-loc-3 city-loc-7
0
1
0 1 8 12
1
end_operator
begin_operator
drive truck-1 city-loc-4 city-loc-1
0
1
0 1 9 0
1
end_operator
begin_operator
drive truck-1 city-loc-4 city-loc-12
0
1
0 1 9 3
1
end_operator
begin_operator
drive truck-1 city-loc-4 city-loc-2
0
1
0 1 9 7
1
end_operator
begin_operator
drive truck-1 city-loc-4 city-loc-7
0
1
0 1 9 12
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-12
0
1
0 1 10 3
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-13
0
1
0 1 10 4
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-14
0
1
0 1 10 5
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-15
0
1
0 1 10 6
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-2
0
1
0 1 10 7
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-3
0
1
0 1 10 8
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-6
0
1
0 1 10 11
1
end_operator
begin_operator
drive truck-1 city-loc-5 city-loc-7
0
1
0 1 10 12
1
end_operator
begin_operator
drive truck-1 city-loc-6 city-loc-11
0
1
0 1 11 2
1
end_operator
begin_operator
drive truck-1 city-loc-6 city-loc-13
0
1
0 1 11 4
1
end_operator
begin_operator
drive truck-1 city-loc-6 city-loc-14
0
1
0 1 11 5
1
end_operator
begin_operator
drive truck-1 city-loc-6 city-loc-15
0
1
0 1 11 6
1
end_operator
begin_operator
drive truck-1 city-loc-6 city-loc-5
0
1
0 1 11 10
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-12
0
1
0 1 12 3
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-14
0
1
0 1 12 5
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-2
0
1
0 1 12 7
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-3
0
1
0 1 12 8
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-4
0
1
0 1 12 9
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-5
0
1
0 1 12 10
1
end_operator
begin_operator
drive truck-1 city-loc-7 city-loc-9
0
1
0 1 12 14
1
end_operator
begin_operator
drive truck-1 city-loc-8 city-loc-9
0
1
0 1 13 14
1
end_operator
begin_operator
drive truck-1 city-loc-9 city-loc-7
0
1
0 1 14 12
1
end_operator
begin_operator
drive truck-1 city-loc-9 city-loc-8
0
1
0 1 14 13
1
end_operator
begin_operator
drive truck-2 city-loc-1 city-loc-4
0
1
0 0 0 9
1
end_operator
begin_operator
drive truck-2 city-loc-10 city-loc-15
0
1
0 0 1 6
1
end_operator
begin_operator
drive truck-2 city-loc-10 city-loc-3
0
1
0 0 1 8
1
end_operator
begin_operator
drive truck-2 city-loc-11 city-loc-15
0
1
0 0 2 6
1
end_operator
begin_operator
drive truck-2 city-loc-11 city-loc-6
0
1
0 0 2 11
1
end_operator
begin_operator
drive truck-2 city-loc-12 city-loc-2
0
1
0 0 3 7
1
end_operator
begin_operator
drive truck-2 city-loc-12 city-loc-4
0
1
0 0 3 9
1
end_operator
begin_operator
drive truck-2 city-loc-12 city-loc-5
0
1
0 0 3 10
1
end_operator
begin_operator
drive truck-2 city-loc-12 city-loc-7
0
1
0 0 3 12
1
end_operator
begin_operator
drive truck-2 city-loc-13 city-loc-14
0
1
0 0 4 5
1
end_operator
begin_operator
drive truck-2 city-loc-13 city-loc-15
0
1
0 0 4 6
1
end_operator
begin_operator
drive truck-2 city-loc-13 city-loc-2
0
1
0 0 4 7
1
end_operator
begin_operator
drive truck-2 city-loc-13 city-loc-5
0
1
0 0 4 10
1
end_operator
begin_operator
drive truck-2 city-loc-13 city-loc-6
0
1
0 0 4 11
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-13
0
1
0 0 5 4
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-15
0
1
0 0 5 6
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-2
0
1
0 0 5 7
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-3
0
1
0 0 5 8
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-5
0
1
0 0 5 10
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-6
0
1
0 0 5 11
1
end_operator
begin_operator
drive truck-2 city-loc-14 city-loc-7
0
1
0 0 5 12
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-10
0
1
0 0 6 1
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-11
0
1
0 0 6 2
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-13
0
1
0 0 6 4
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-14
0
1
0 0 6 5
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-3
0
1
0 0 6 8
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-5
0
1
0 0 6 10
1
end_operator
begin_operator
drive truck-2 city-loc-15 city-loc-6
0
1
0 0 6 11
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-12
0
1
0 0 7 3
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-13
0
1
0 0 7 4
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-14
0
1
0 0 7 5
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-4
0
1
0 0 7 9
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-5
0
1
0 0 7 10
1
end_operator
begin_operator
drive truck-2 city-loc-2 city-loc-7
0
1
0 0 7 12
1
end_operator
begin_operator
drive truck-2 city-loc-3 city-loc-10
0
1
0 0 8 1
1
end_operator
begin_operator
drive truck-2 city-loc-3 city-loc-14
0
1
0 0 8 5
1
end_operator
begin_operator
drive truck-2 city-loc-3 city-loc-15
0
1
0 0 8 6
1
end_operator
begin_operator
drive truck-2 city-loc-3 city-loc-5
0
1
0 0 8 10
1
end_operator
begin_operator
drive truck-2 city-loc-3 city-loc-7
0
1
0 0 8 12
1
end_operator
begin_operator
drive truck-2 city-loc-4 city-loc-1
0
1
0 0 9 0
1
end_operator
begin_operator
drive truck-2 city-loc-4 city-loc-12
0
1
0 0 9 3
1
end_operator
begin_operator
drive truck-2 city-loc-4 city-loc-2
0
1
0 0 9 7
1
end_operator
begin_operator
drive truck-2 city-loc-4 city-loc-7
0
1
0 0 9 12
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-12
0
1
0 0 10 3
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-13
0
1
0 0 10 4
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-14
0
1
0 0 10 5
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-15
0
1
0 0 10 6
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-2
0
1
0 0 10 7
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-3
0
1
0 0 10 8
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-6
0
1
0 0 10 11
1
end_operator
begin_operator
drive truck-2 city-loc-5 city-loc-7
0
1
0 0 10 12
1
end_operator
begin_operator
drive truck-2 city-loc-6 city-loc-11
0
1
0 0 11 2
1
end_operator
begin_operator
drive truck-2 city-loc-6 city-loc-13
0
1
0 0 11 4
1
end_operator
begin_operator
drive truck-2 city-loc-6 city-loc-14
0
1
0 0 11 5
1
end_operator
begin_operator
drive truck-2 city-loc-6 city-loc-15
0
1
0 0 11 6
1
end_operator
begin_operator
drive truck-2 city-loc-6 city-loc-5
0
1
0 0 11 10
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-12
0
1
0 0 12 3
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-14
0
1
0 0 12 5
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-2
0
1
0 0 12 7
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-3
0
1
0 0 12 8
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-4
0
1
0 0 12 9
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-5
0
1
0 0 12 10
1
end_operator
begin_operator
drive truck-2 city-loc-7 city-loc-9
0
1
0 0 12 14
1
end_operator
begin_operator
drive truck-2 city-loc-8 city-loc-9
0
1
0 0 13 14
1
end_operator
begin_operator
drive truck-2 city-loc-9 city-loc-7
0
1
0 0 14 12
1
end_operator
begin_operator
drive truck-2 city-loc-9 city-loc-8
0
1
0 0 14 13
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-1 capacity-0 capacity-1
1
1 0
2
0 2 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-1 capacity-1 capacity-2
1
1 0
2
0 2 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-1 capacity-2 capacity-3
1
1 0
2
0 2 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-1 capacity-3 capacity-4
1
1 0
2
0 2 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-2 capacity-0 capacity-1
1
1 0
2
0 3 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-2 capacity-1 capacity-2
1
1 0
2
0 3 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-2 capacity-2 capacity-3
1
1 0
2
0 3 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-2 capacity-3 capacity-4
1
1 0
2
0 3 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-3 capacity-0 capacity-1
1
1 0
2
0 4 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-3 capacity-1 capacity-2
1
1 0
2
0 4 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-3 capacity-2 capacity-3
1
1 0
2
0 4 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-3 capacity-3 capacity-4
1
1 0
2
0 4 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-4 capacity-0 capacity-1
1
1 0
2
0 5 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-4 capacity-1 capacity-2
1
1 0
2
0 5 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-4 capacity-2 capacity-3
1
1 0
2
0 5 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-4 capacity-3 capacity-4
1
1 0
2
0 5 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-5 capacity-0 capacity-1
1
1 0
2
0 6 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-5 capacity-1 capacity-2
1
1 0
2
0 6 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-5 capacity-2 capacity-3
1
1 0
2
0 6 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-5 capacity-3 capacity-4
1
1 0
2
0 6 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-6 capacity-0 capacity-1
1
1 0
2
0 9 15 0
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-6 capacity-1 capacity-2
1
1 0
2
0 9 15 0
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-6 capacity-2 capacity-3
1
1 0
2
0 9 15 0
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-1 package-6 capacity-3 capacity-4
1
1 0
2
0 9 15 0
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-1 capacity-0 capacity-1
1
1 1
2
0 2 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-1 capacity-1 capacity-2
1
1 1
2
0 2 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-1 capacity-2 capacity-3
1
1 1
2
0 2 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-1 capacity-3 capacity-4
1
1 1
2
0 2 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-2 capacity-0 capacity-1
1
1 1
2
0 3 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-2 capacity-1 capacity-2
1
1 1
2
0 3 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-2 capacity-2 capacity-3
1
1 1
2
0 3 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-2 capacity-3 capacity-4
1
1 1
2
0 3 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-3 capacity-0 capacity-1
1
1 1
2
0 4 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-3 capacity-1 capacity-2
1
1 1
2
0 4 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-3 capacity-2 capacity-3
1
1 1
2
0 4 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-3 capacity-3 capacity-4
1
1 1
2
0 4 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-4 capacity-0 capacity-1
1
1 1
2
0 5 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-4 capacity-1 capacity-2
1
1 1
2
0 5 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-4 capacity-2 capacity-3
1
1 1
2
0 5 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-4 capacity-3 capacity-4
1
1 1
2
0 5 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-5 capacity-0 capacity-1
1
1 1
2
0 6 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-5 capacity-1 capacity-2
1
1 1
2
0 6 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-5 capacity-2 capacity-3
1
1 1
2
0 6 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-5 capacity-3 capacity-4
1
1 1
2
0 6 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-6 capacity-0 capacity-1
1
1 1
2
0 9 15 1
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-6 capacity-1 capacity-2
1
1 1
2
0 9 15 1
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-6 capacity-2 capacity-3
1
1 1
2
0 9 15 1
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-10 package-6 capacity-3 capacity-4
1
1 1
2
0 9 15 1
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-1 capacity-0 capacity-1
1
1 2
2
0 2 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-1 capacity-1 capacity-2
1
1 2
2
0 2 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-1 capacity-2 capacity-3
1
1 2
2
0 2 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-1 capacity-3 capacity-4
1
1 2
2
0 2 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-2 capacity-0 capacity-1
1
1 2
2
0 3 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-2 capacity-1 capacity-2
1
1 2
2
0 3 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-2 capacity-2 capacity-3
1
1 2
2
0 3 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-2 capacity-3 capacity-4
1
1 2
2
0 3 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-3 capacity-0 capacity-1
1
1 2
2
0 4 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-3 capacity-1 capacity-2
1
1 2
2
0 4 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-3 capacity-2 capacity-3
1
1 2
2
0 4 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-3 capacity-3 capacity-4
1
1 2
2
0 4 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-4 capacity-0 capacity-1
1
1 2
2
0 5 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-4 capacity-1 capacity-2
1
1 2
2
0 5 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-4 capacity-2 capacity-3
1
1 2
2
0 5 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-4 capacity-3 capacity-4
1
1 2
2
0 5 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-5 capacity-0 capacity-1
1
1 2
2
0 6 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-5 capacity-1 capacity-2
1
1 2
2
0 6 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-5 capacity-2 capacity-3
1
1 2
2
0 6 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-5 capacity-3 capacity-4
1
1 2
2
0 6 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-6 capacity-0 capacity-1
1
1 2
2
0 9 15 2
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-6 capacity-1 capacity-2
1
1 2
2
0 9 15 2
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-6 capacity-2 capacity-3
1
1 2
2
0 9 15 2
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-11 package-6 capacity-3 capacity-4
1
1 2
2
0 9 15 2
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-1 capacity-0 capacity-1
1
1 3
2
0 2 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-1 capacity-1 capacity-2
1
1 3
2
0 2 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-1 capacity-2 capacity-3
1
1 3
2
0 2 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-1 capacity-3 capacity-4
1
1 3
2
0 2 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-2 capacity-0 capacity-1
1
1 3
2
0 3 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-2 capacity-1 capacity-2
1
1 3
2
0 3 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-2 capacity-2 capacity-3
1
1 3
2
0 3 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-2 capacity-3 capacity-4
1
1 3
2
0 3 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-3 capacity-0 capacity-1
1
1 3
2
0 4 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-3 capacity-1 capacity-2
1
1 3
2
0 4 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-3 capacity-2 capacity-3
1
1 3
2
0 4 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-3 capacity-3 capacity-4
1
1 3
2
0 4 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-4 capacity-0 capacity-1
1
1 3
2
0 5 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-4 capacity-1 capacity-2
1
1 3
2
0 5 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-4 capacity-2 capacity-3
1
1 3
2
0 5 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-4 capacity-3 capacity-4
1
1 3
2
0 5 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-5 capacity-0 capacity-1
1
1 3
2
0 6 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-5 capacity-1 capacity-2
1
1 3
2
0 6 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-5 capacity-2 capacity-3
1
1 3
2
0 6 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-5 capacity-3 capacity-4
1
1 3
2
0 6 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-6 capacity-0 capacity-1
1
1 3
2
0 9 15 3
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-6 capacity-1 capacity-2
1
1 3
2
0 9 15 3
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-6 capacity-2 capacity-3
1
1 3
2
0 9 15 3
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-12 package-6 capacity-3 capacity-4
1
1 3
2
0 9 15 3
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-1 capacity-0 capacity-1
1
1 4
2
0 2 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-1 capacity-1 capacity-2
1
1 4
2
0 2 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-1 capacity-2 capacity-3
1
1 4
2
0 2 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-1 capacity-3 capacity-4
1
1 4
2
0 2 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-2 capacity-0 capacity-1
1
1 4
2
0 3 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-2 capacity-1 capacity-2
1
1 4
2
0 3 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-2 capacity-2 capacity-3
1
1 4
2
0 3 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-2 capacity-3 capacity-4
1
1 4
2
0 3 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-3 capacity-0 capacity-1
1
1 4
2
0 4 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-3 capacity-1 capacity-2
1
1 4
2
0 4 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-3 capacity-2 capacity-3
1
1 4
2
0 4 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-3 capacity-3 capacity-4
1
1 4
2
0 4 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-4 capacity-0 capacity-1
1
1 4
2
0 5 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-4 capacity-1 capacity-2
1
1 4
2
0 5 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-4 capacity-2 capacity-3
1
1 4
2
0 5 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-4 capacity-3 capacity-4
1
1 4
2
0 5 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-5 capacity-0 capacity-1
1
1 4
2
0 6 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-5 capacity-1 capacity-2
1
1 4
2
0 6 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-5 capacity-2 capacity-3
1
1 4
2
0 6 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-5 capacity-3 capacity-4
1
1 4
2
0 6 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-6 capacity-0 capacity-1
1
1 4
2
0 9 15 4
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-6 capacity-1 capacity-2
1
1 4
2
0 9 15 4
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-6 capacity-2 capacity-3
1
1 4
2
0 9 15 4
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-13 package-6 capacity-3 capacity-4
1
1 4
2
0 9 15 4
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-1 capacity-0 capacity-1
1
1 5
2
0 2 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-1 capacity-1 capacity-2
1
1 5
2
0 2 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-1 capacity-2 capacity-3
1
1 5
2
0 2 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-1 capacity-3 capacity-4
1
1 5
2
0 2 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-2 capacity-0 capacity-1
1
1 5
2
0 3 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-2 capacity-1 capacity-2
1
1 5
2
0 3 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-2 capacity-2 capacity-3
1
1 5
2
0 3 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-2 capacity-3 capacity-4
1
1 5
2
0 3 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-3 capacity-0 capacity-1
1
1 5
2
0 4 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-3 capacity-1 capacity-2
1
1 5
2
0 4 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-3 capacity-2 capacity-3
1
1 5
2
0 4 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-3 capacity-3 capacity-4
1
1 5
2
0 4 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-4 capacity-0 capacity-1
1
1 5
2
0 5 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-4 capacity-1 capacity-2
1
1 5
2
0 5 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-4 capacity-2 capacity-3
1
1 5
2
0 5 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-4 capacity-3 capacity-4
1
1 5
2
0 5 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-5 capacity-0 capacity-1
1
1 5
2
0 6 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-5 capacity-1 capacity-2
1
1 5
2
0 6 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-5 capacity-2 capacity-3
1
1 5
2
0 6 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-5 capacity-3 capacity-4
1
1 5
2
0 6 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-6 capacity-0 capacity-1
1
1 5
2
0 9 15 5
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-6 capacity-1 capacity-2
1
1 5
2
0 9 15 5
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-6 capacity-2 capacity-3
1
1 5
2
0 9 15 5
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-14 package-6 capacity-3 capacity-4
1
1 5
2
0 9 15 5
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-1 capacity-0 capacity-1
1
1 6
2
0 2 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-1 capacity-1 capacity-2
1
1 6
2
0 2 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-1 capacity-2 capacity-3
1
1 6
2
0 2 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-1 capacity-3 capacity-4
1
1 6
2
0 2 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-2 capacity-0 capacity-1
1
1 6
2
0 3 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-2 capacity-1 capacity-2
1
1 6
2
0 3 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-2 capacity-2 capacity-3
1
1 6
2
0 3 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-2 capacity-3 capacity-4
1
1 6
2
0 3 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-3 capacity-0 capacity-1
1
1 6
2
0 4 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-3 capacity-1 capacity-2
1
1 6
2
0 4 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-3 capacity-2 capacity-3
1
1 6
2
0 4 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-3 capacity-3 capacity-4
1
1 6
2
0 4 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-4 capacity-0 capacity-1
1
1 6
2
0 5 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-4 capacity-1 capacity-2
1
1 6
2
0 5 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-4 capacity-2 capacity-3
1
1 6
2
0 5 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-4 capacity-3 capacity-4
1
1 6
2
0 5 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-5 capacity-0 capacity-1
1
1 6
2
0 6 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-5 capacity-1 capacity-2
1
1 6
2
0 6 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-5 capacity-2 capacity-3
1
1 6
2
0 6 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-5 capacity-3 capacity-4
1
1 6
2
0 6 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-6 capacity-0 capacity-1
1
1 6
2
0 9 15 6
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-6 capacity-1 capacity-2
1
1 6
2
0 9 15 6
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-6 capacity-2 capacity-3
1
1 6
2
0 9 15 6
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-15 package-6 capacity-3 capacity-4
1
1 6
2
0 9 15 6
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-1 capacity-0 capacity-1
1
1 7
2
0 2 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-1 capacity-1 capacity-2
1
1 7
2
0 2 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-1 capacity-2 capacity-3
1
1 7
2
0 2 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-1 capacity-3 capacity-4
1
1 7
2
0 2 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-2 capacity-0 capacity-1
1
1 7
2
0 3 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-2 capacity-1 capacity-2
1
1 7
2
0 3 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-2 capacity-2 capacity-3
1
1 7
2
0 3 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-2 capacity-3 capacity-4
1
1 7
2
0 3 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-3 capacity-0 capacity-1
1
1 7
2
0 4 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-3 capacity-1 capacity-2
1
1 7
2
0 4 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-3 capacity-2 capacity-3
1
1 7
2
0 4 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-3 capacity-3 capacity-4
1
1 7
2
0 4 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-4 capacity-0 capacity-1
1
1 7
2
0 5 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-4 capacity-1 capacity-2
1
1 7
2
0 5 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-4 capacity-2 capacity-3
1
1 7
2
0 5 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-4 capacity-3 capacity-4
1
1 7
2
0 5 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-5 capacity-0 capacity-1
1
1 7
2
0 6 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-5 capacity-1 capacity-2
1
1 7
2
0 6 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-5 capacity-2 capacity-3
1
1 7
2
0 6 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-5 capacity-3 capacity-4
1
1 7
2
0 6 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-6 capacity-0 capacity-1
1
1 7
2
0 9 15 7
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-6 capacity-1 capacity-2
1
1 7
2
0 9 15 7
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-6 capacity-2 capacity-3
1
1 7
2
0 9 15 7
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-2 package-6 capacity-3 capacity-4
1
1 7
2
0 9 15 7
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-1 capacity-0 capacity-1
1
1 8
2
0 2 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-1 capacity-1 capacity-2
1
1 8
2
0 2 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-1 capacity-2 capacity-3
1
1 8
2
0 2 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-1 capacity-3 capacity-4
1
1 8
2
0 2 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-2 capacity-0 capacity-1
1
1 8
2
0 3 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-2 capacity-1 capacity-2
1
1 8
2
0 3 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-2 capacity-2 capacity-3
1
1 8
2
0 3 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-2 capacity-3 capacity-4
1
1 8
2
0 3 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-3 capacity-0 capacity-1
1
1 8
2
0 4 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-3 capacity-1 capacity-2
1
1 8
2
0 4 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-3 capacity-2 capacity-3
1
1 8
2
0 4 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-3 capacity-3 capacity-4
1
1 8
2
0 4 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-4 capacity-0 capacity-1
1
1 8
2
0 5 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-4 capacity-1 capacity-2
1
1 8
2
0 5 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-4 capacity-2 capacity-3
1
1 8
2
0 5 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-4 capacity-3 capacity-4
1
1 8
2
0 5 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-5 capacity-0 capacity-1
1
1 8
2
0 6 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-5 capacity-1 capacity-2
1
1 8
2
0 6 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-5 capacity-2 capacity-3
1
1 8
2
0 6 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-5 capacity-3 capacity-4
1
1 8
2
0 6 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-6 capacity-0 capacity-1
1
1 8
2
0 9 15 8
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-6 capacity-1 capacity-2
1
1 8
2
0 9 15 8
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-6 capacity-2 capacity-3
1
1 8
2
0 9 15 8
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-3 package-6 capacity-3 capacity-4
1
1 8
2
0 9 15 8
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-1 capacity-0 capacity-1
1
1 9
2
0 2 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-1 capacity-1 capacity-2
1
1 9
2
0 2 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-1 capacity-2 capacity-3
1
1 9
2
0 2 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-1 capacity-3 capacity-4
1
1 9
2
0 2 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-2 capacity-0 capacity-1
1
1 9
2
0 3 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-2 capacity-1 capacity-2
1
1 9
2
0 3 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-2 capacity-2 capacity-3
1
1 9
2
0 3 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-2 capacity-3 capacity-4
1
1 9
2
0 3 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-3 capacity-0 capacity-1
1
1 9
2
0 4 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-3 capacity-1 capacity-2
1
1 9
2
0 4 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-3 capacity-2 capacity-3
1
1 9
2
0 4 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-3 capacity-3 capacity-4
1
1 9
2
0 4 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-4 capacity-0 capacity-1
1
1 9
2
0 5 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-4 capacity-1 capacity-2
1
1 9
2
0 5 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-4 capacity-2 capacity-3
1
1 9
2
0 5 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-4 capacity-3 capacity-4
1
1 9
2
0 5 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-5 capacity-0 capacity-1
1
1 9
2
0 6 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-5 capacity-1 capacity-2
1
1 9
2
0 6 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-5 capacity-2 capacity-3
1
1 9
2
0 6 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-5 capacity-3 capacity-4
1
1 9
2
0 6 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-6 capacity-0 capacity-1
1
1 9
2
0 9 15 9
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-6 capacity-1 capacity-2
1
1 9
2
0 9 15 9
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-6 capacity-2 capacity-3
1
1 9
2
0 9 15 9
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-4 package-6 capacity-3 capacity-4
1
1 9
2
0 9 15 9
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-1 capacity-0 capacity-1
1
1 10
2
0 2 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-1 capacity-1 capacity-2
1
1 10
2
0 2 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-1 capacity-2 capacity-3
1
1 10
2
0 2 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-1 capacity-3 capacity-4
1
1 10
2
0 2 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-2 capacity-0 capacity-1
1
1 10
2
0 3 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-2 capacity-1 capacity-2
1
1 10
2
0 3 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-2 capacity-2 capacity-3
1
1 10
2
0 3 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-2 capacity-3 capacity-4
1
1 10
2
0 3 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-3 capacity-0 capacity-1
1
1 10
2
0 4 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-3 capacity-1 capacity-2
1
1 10
2
0 4 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-3 capacity-2 capacity-3
1
1 10
2
0 4 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-3 capacity-3 capacity-4
1
1 10
2
0 4 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-4 capacity-0 capacity-1
1
1 10
2
0 5 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-4 capacity-1 capacity-2
1
1 10
2
0 5 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-4 capacity-2 capacity-3
1
1 10
2
0 5 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-4 capacity-3 capacity-4
1
1 10
2
0 5 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-5 capacity-0 capacity-1
1
1 10
2
0 6 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-5 capacity-1 capacity-2
1
1 10
2
0 6 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-5 capacity-2 capacity-3
1
1 10
2
0 6 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-5 capacity-3 capacity-4
1
1 10
2
0 6 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-6 capacity-0 capacity-1
1
1 10
2
0 9 15 10
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-6 capacity-1 capacity-2
1
1 10
2
0 9 15 10
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-6 capacity-2 capacity-3
1
1 10
2
0 9 15 10
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-5 package-6 capacity-3 capacity-4
1
1 10
2
0 9 15 10
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-1 capacity-0 capacity-1
1
1 11
2
0 2 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-1 capacity-1 capacity-2
1
1 11
2
0 2 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-1 capacity-2 capacity-3
1
1 11
2
0 2 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-1 capacity-3 capacity-4
1
1 11
2
0 2 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-2 capacity-0 capacity-1
1
1 11
2
0 3 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-2 capacity-1 capacity-2
1
1 11
2
0 3 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-2 capacity-2 capacity-3
1
1 11
2
0 3 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-2 capacity-3 capacity-4
1
1 11
2
0 3 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-3 capacity-0 capacity-1
1
1 11
2
0 4 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-3 capacity-1 capacity-2
1
1 11
2
0 4 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-3 capacity-2 capacity-3
1
1 11
2
0 4 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-3 capacity-3 capacity-4
1
1 11
2
0 4 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-4 capacity-0 capacity-1
1
1 11
2
0 5 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-4 capacity-1 capacity-2
1
1 11
2
0 5 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-4 capacity-2 capacity-3
1
1 11
2
0 5 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-4 capacity-3 capacity-4
1
1 11
2
0 5 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-5 capacity-0 capacity-1
1
1 11
2
0 6 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-5 capacity-1 capacity-2
1
1 11
2
0 6 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-5 capacity-2 capacity-3
1
1 11
2
0 6 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-5 capacity-3 capacity-4
1
1 11
2
0 6 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-6 capacity-0 capacity-1
1
1 11
2
0 9 15 11
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-6 capacity-1 capacity-2
1
1 11
2
0 9 15 11
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-6 capacity-2 capacity-3
1
1 11
2
0 9 15 11
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-6 package-6 capacity-3 capacity-4
1
1 11
2
0 9 15 11
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-1 capacity-0 capacity-1
1
1 12
2
0 2 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-1 capacity-1 capacity-2
1
1 12
2
0 2 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-1 capacity-2 capacity-3
1
1 12
2
0 2 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-1 capacity-3 capacity-4
1
1 12
2
0 2 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-2 capacity-0 capacity-1
1
1 12
2
0 3 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-2 capacity-1 capacity-2
1
1 12
2
0 3 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-2 capacity-2 capacity-3
1
1 12
2
0 3 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-2 capacity-3 capacity-4
1
1 12
2
0 3 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-3 capacity-0 capacity-1
1
1 12
2
0 4 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-3 capacity-1 capacity-2
1
1 12
2
0 4 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-3 capacity-2 capacity-3
1
1 12
2
0 4 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-3 capacity-3 capacity-4
1
1 12
2
0 4 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-4 capacity-0 capacity-1
1
1 12
2
0 5 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-4 capacity-1 capacity-2
1
1 12
2
0 5 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-4 capacity-2 capacity-3
1
1 12
2
0 5 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-4 capacity-3 capacity-4
1
1 12
2
0 5 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-5 capacity-0 capacity-1
1
1 12
2
0 6 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-5 capacity-1 capacity-2
1
1 12
2
0 6 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-5 capacity-2 capacity-3
1
1 12
2
0 6 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-5 capacity-3 capacity-4
1
1 12
2
0 6 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-6 capacity-0 capacity-1
1
1 12
2
0 9 15 12
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-6 capacity-1 capacity-2
1
1 12
2
0 9 15 12
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-6 capacity-2 capacity-3
1
1 12
2
0 9 15 12
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-7 package-6 capacity-3 capacity-4
1
1 12
2
0 9 15 12
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-1 capacity-0 capacity-1
1
1 13
2
0 2 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-1 capacity-1 capacity-2
1
1 13
2
0 2 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-1 capacity-2 capacity-3
1
1 13
2
0 2 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-1 capacity-3 capacity-4
1
1 13
2
0 2 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-2 capacity-0 capacity-1
1
1 13
2
0 3 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-2 capacity-1 capacity-2
1
1 13
2
0 3 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-2 capacity-2 capacity-3
1
1 13
2
0 3 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-2 capacity-3 capacity-4
1
1 13
2
0 3 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-3 capacity-0 capacity-1
1
1 13
2
0 4 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-3 capacity-1 capacity-2
1
1 13
2
0 4 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-3 capacity-2 capacity-3
1
1 13
2
0 4 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-3 capacity-3 capacity-4
1
1 13
2
0 4 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-4 capacity-0 capacity-1
1
1 13
2
0 5 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-4 capacity-1 capacity-2
1
1 13
2
0 5 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-4 capacity-2 capacity-3
1
1 13
2
0 5 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-4 capacity-3 capacity-4
1
1 13
2
0 5 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-5 capacity-0 capacity-1
1
1 13
2
0 6 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-5 capacity-1 capacity-2
1
1 13
2
0 6 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-5 capacity-2 capacity-3
1
1 13
2
0 6 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-5 capacity-3 capacity-4
1
1 13
2
0 6 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-6 capacity-0 capacity-1
1
1 13
2
0 9 15 13
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-6 capacity-1 capacity-2
1
1 13
2
0 9 15 13
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-6 capacity-2 capacity-3
1
1 13
2
0 9 15 13
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-8 package-6 capacity-3 capacity-4
1
1 13
2
0 9 15 13
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-1 capacity-0 capacity-1
1
1 14
2
0 2 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-1 capacity-1 capacity-2
1
1 14
2
0 2 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-1 capacity-2 capacity-3
1
1 14
2
0 2 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-1 capacity-3 capacity-4
1
1 14
2
0 2 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-2 capacity-0 capacity-1
1
1 14
2
0 3 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-2 capacity-1 capacity-2
1
1 14
2
0 3 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-2 capacity-2 capacity-3
1
1 14
2
0 3 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-2 capacity-3 capacity-4
1
1 14
2
0 3 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-3 capacity-0 capacity-1
1
1 14
2
0 4 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-3 capacity-1 capacity-2
1
1 14
2
0 4 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-3 capacity-2 capacity-3
1
1 14
2
0 4 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-3 capacity-3 capacity-4
1
1 14
2
0 4 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-4 capacity-0 capacity-1
1
1 14
2
0 5 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-4 capacity-1 capacity-2
1
1 14
2
0 5 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-4 capacity-2 capacity-3
1
1 14
2
0 5 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-4 capacity-3 capacity-4
1
1 14
2
0 5 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-5 capacity-0 capacity-1
1
1 14
2
0 6 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-5 capacity-1 capacity-2
1
1 14
2
0 6 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-5 capacity-2 capacity-3
1
1 14
2
0 6 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-5 capacity-3 capacity-4
1
1 14
2
0 6 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-6 capacity-0 capacity-1
1
1 14
2
0 9 15 14
0 7 0 1
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-6 capacity-1 capacity-2
1
1 14
2
0 9 15 14
0 7 1 2
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-6 capacity-2 capacity-3
1
1 14
2
0 9 15 14
0 7 2 3
1
end_operator
begin_operator
drop truck-1 city-loc-9 package-6 capacity-3 capacity-4
1
1 14
2
0 9 15 14
0 7 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-1 capacity-0 capacity-1
1
0 0
2
0 2 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-1 capacity-1 capacity-2
1
0 0
2
0 2 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-1 capacity-2 capacity-3
1
0 0
2
0 2 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-1 capacity-3 capacity-4
1
0 0
2
0 2 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-2 capacity-0 capacity-1
1
0 0
2
0 3 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-2 capacity-1 capacity-2
1
0 0
2
0 3 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-2 capacity-2 capacity-3
1
0 0
2
0 3 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-2 capacity-3 capacity-4
1
0 0
2
0 3 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-3 capacity-0 capacity-1
1
0 0
2
0 4 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-3 capacity-1 capacity-2
1
0 0
2
0 4 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-3 capacity-2 capacity-3
1
0 0
2
0 4 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-3 capacity-3 capacity-4
1
0 0
2
0 4 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-4 capacity-0 capacity-1
1
0 0
2
0 5 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-4 capacity-1 capacity-2
1
0 0
2
0 5 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-4 capacity-2 capacity-3
1
0 0
2
0 5 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-4 capacity-3 capacity-4
1
0 0
2
0 5 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-5 capacity-0 capacity-1
1
0 0
2
0 6 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-5 capacity-1 capacity-2
1
0 0
2
0 6 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-5 capacity-2 capacity-3
1
0 0
2
0 6 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-5 capacity-3 capacity-4
1
0 0
2
0 6 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-6 capacity-0 capacity-1
1
0 0
2
0 9 16 0
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-6 capacity-1 capacity-2
1
0 0
2
0 9 16 0
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-6 capacity-2 capacity-3
1
0 0
2
0 9 16 0
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-1 package-6 capacity-3 capacity-4
1
0 0
2
0 9 16 0
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-1 capacity-0 capacity-1
1
0 1
2
0 2 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-1 capacity-1 capacity-2
1
0 1
2
0 2 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-1 capacity-2 capacity-3
1
0 1
2
0 2 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-1 capacity-3 capacity-4
1
0 1
2
0 2 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-2 capacity-0 capacity-1
1
0 1
2
0 3 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-2 capacity-1 capacity-2
1
0 1
2
0 3 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-2 capacity-2 capacity-3
1
0 1
2
0 3 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-2 capacity-3 capacity-4
1
0 1
2
0 3 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-3 capacity-0 capacity-1
1
0 1
2
0 4 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-3 capacity-1 capacity-2
1
0 1
2
0 4 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-3 capacity-2 capacity-3
1
0 1
2
0 4 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-3 capacity-3 capacity-4
1
0 1
2
0 4 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-4 capacity-0 capacity-1
1
0 1
2
0 5 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-4 capacity-1 capacity-2
1
0 1
2
0 5 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-4 capacity-2 capacity-3
1
0 1
2
0 5 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-4 capacity-3 capacity-4
1
0 1
2
0 5 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-5 capacity-0 capacity-1
1
0 1
2
0 6 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-5 capacity-1 capacity-2
1
0 1
2
0 6 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-5 capacity-2 capacity-3
1
0 1
2
0 6 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-5 capacity-3 capacity-4
1
0 1
2
0 6 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-6 capacity-0 capacity-1
1
0 1
2
0 9 16 1
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-6 capacity-1 capacity-2
1
0 1
2
0 9 16 1
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-6 capacity-2 capacity-3
1
0 1
2
0 9 16 1
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-10 package-6 capacity-3 capacity-4
1
0 1
2
0 9 16 1
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-1 capacity-0 capacity-1
1
0 2
2
0 2 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-1 capacity-1 capacity-2
1
0 2
2
0 2 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-1 capacity-2 capacity-3
1
0 2
2
0 2 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-1 capacity-3 capacity-4
1
0 2
2
0 2 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-2 capacity-0 capacity-1
1
0 2
2
0 3 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-2 capacity-1 capacity-2
1
0 2
2
0 3 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-2 capacity-2 capacity-3
1
0 2
2
0 3 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-2 capacity-3 capacity-4
1
0 2
2
0 3 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-3 capacity-0 capacity-1
1
0 2
2
0 4 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-3 capacity-1 capacity-2
1
0 2
2
0 4 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-3 capacity-2 capacity-3
1
0 2
2
0 4 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-3 capacity-3 capacity-4
1
0 2
2
0 4 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-4 capacity-0 capacity-1
1
0 2
2
0 5 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-4 capacity-1 capacity-2
1
0 2
2
0 5 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-4 capacity-2 capacity-3
1
0 2
2
0 5 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-4 capacity-3 capacity-4
1
0 2
2
0 5 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-5 capacity-0 capacity-1
1
0 2
2
0 6 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-5 capacity-1 capacity-2
1
0 2
2
0 6 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-5 capacity-2 capacity-3
1
0 2
2
0 6 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-5 capacity-3 capacity-4
1
0 2
2
0 6 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-6 capacity-0 capacity-1
1
0 2
2
0 9 16 2
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-6 capacity-1 capacity-2
1
0 2
2
0 9 16 2
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-6 capacity-2 capacity-3
1
0 2
2
0 9 16 2
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-11 package-6 capacity-3 capacity-4
1
0 2
2
0 9 16 2
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-1 capacity-0 capacity-1
1
0 3
2
0 2 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-1 capacity-1 capacity-2
1
0 3
2
0 2 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-1 capacity-2 capacity-3
1
0 3
2
0 2 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-1 capacity-3 capacity-4
1
0 3
2
0 2 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-2 capacity-0 capacity-1
1
0 3
2
0 3 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-2 capacity-1 capacity-2
1
0 3
2
0 3 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-2 capacity-2 capacity-3
1
0 3
2
0 3 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-2 capacity-3 capacity-4
1
0 3
2
0 3 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-3 capacity-0 capacity-1
1
0 3
2
0 4 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-3 capacity-1 capacity-2
1
0 3
2
0 4 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-3 capacity-2 capacity-3
1
0 3
2
0 4 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-3 capacity-3 capacity-4
1
0 3
2
0 4 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-4 capacity-0 capacity-1
1
0 3
2
0 5 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-4 capacity-1 capacity-2
1
0 3
2
0 5 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-4 capacity-2 capacity-3
1
0 3
2
0 5 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-4 capacity-3 capacity-4
1
0 3
2
0 5 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-5 capacity-0 capacity-1
1
0 3
2
0 6 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-5 capacity-1 capacity-2
1
0 3
2
0 6 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-5 capacity-2 capacity-3
1
0 3
2
0 6 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-5 capacity-3 capacity-4
1
0 3
2
0 6 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-6 capacity-0 capacity-1
1
0 3
2
0 9 16 3
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-6 capacity-1 capacity-2
1
0 3
2
0 9 16 3
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-6 capacity-2 capacity-3
1
0 3
2
0 9 16 3
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-12 package-6 capacity-3 capacity-4
1
0 3
2
0 9 16 3
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-1 capacity-0 capacity-1
1
0 4
2
0 2 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-1 capacity-1 capacity-2
1
0 4
2
0 2 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-1 capacity-2 capacity-3
1
0 4
2
0 2 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-1 capacity-3 capacity-4
1
0 4
2
0 2 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-2 capacity-0 capacity-1
1
0 4
2
0 3 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-2 capacity-1 capacity-2
1
0 4
2
0 3 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-2 capacity-2 capacity-3
1
0 4
2
0 3 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-2 capacity-3 capacity-4
1
0 4
2
0 3 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-3 capacity-0 capacity-1
1
0 4
2
0 4 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-3 capacity-1 capacity-2
1
0 4
2
0 4 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-3 capacity-2 capacity-3
1
0 4
2
0 4 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-3 capacity-3 capacity-4
1
0 4
2
0 4 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-4 capacity-0 capacity-1
1
0 4
2
0 5 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-4 capacity-1 capacity-2
1
0 4
2
0 5 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-4 capacity-2 capacity-3
1
0 4
2
0 5 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-4 capacity-3 capacity-4
1
0 4
2
0 5 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-5 capacity-0 capacity-1
1
0 4
2
0 6 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-5 capacity-1 capacity-2
1
0 4
2
0 6 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-5 capacity-2 capacity-3
1
0 4
2
0 6 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-5 capacity-3 capacity-4
1
0 4
2
0 6 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-6 capacity-0 capacity-1
1
0 4
2
0 9 16 4
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-6 capacity-1 capacity-2
1
0 4
2
0 9 16 4
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-6 capacity-2 capacity-3
1
0 4
2
0 9 16 4
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-13 package-6 capacity-3 capacity-4
1
0 4
2
0 9 16 4
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-1 capacity-0 capacity-1
1
0 5
2
0 2 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-1 capacity-1 capacity-2
1
0 5
2
0 2 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-1 capacity-2 capacity-3
1
0 5
2
0 2 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-1 capacity-3 capacity-4
1
0 5
2
0 2 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-2 capacity-0 capacity-1
1
0 5
2
0 3 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-2 capacity-1 capacity-2
1
0 5
2
0 3 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-2 capacity-2 capacity-3
1
0 5
2
0 3 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-2 capacity-3 capacity-4
1
0 5
2
0 3 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-3 capacity-0 capacity-1
1
0 5
2
0 4 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-3 capacity-1 capacity-2
1
0 5
2
0 4 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-3 capacity-2 capacity-3
1
0 5
2
0 4 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-3 capacity-3 capacity-4
1
0 5
2
0 4 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-4 capacity-0 capacity-1
1
0 5
2
0 5 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-4 capacity-1 capacity-2
1
0 5
2
0 5 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-4 capacity-2 capacity-3
1
0 5
2
0 5 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-4 capacity-3 capacity-4
1
0 5
2
0 5 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-5 capacity-0 capacity-1
1
0 5
2
0 6 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-5 capacity-1 capacity-2
1
0 5
2
0 6 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-5 capacity-2 capacity-3
1
0 5
2
0 6 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-5 capacity-3 capacity-4
1
0 5
2
0 6 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-6 capacity-0 capacity-1
1
0 5
2
0 9 16 5
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-6 capacity-1 capacity-2
1
0 5
2
0 9 16 5
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-6 capacity-2 capacity-3
1
0 5
2
0 9 16 5
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-14 package-6 capacity-3 capacity-4
1
0 5
2
0 9 16 5
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-1 capacity-0 capacity-1
1
0 6
2
0 2 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-1 capacity-1 capacity-2
1
0 6
2
0 2 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-1 capacity-2 capacity-3
1
0 6
2
0 2 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-1 capacity-3 capacity-4
1
0 6
2
0 2 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-2 capacity-0 capacity-1
1
0 6
2
0 3 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-2 capacity-1 capacity-2
1
0 6
2
0 3 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-2 capacity-2 capacity-3
1
0 6
2
0 3 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-2 capacity-3 capacity-4
1
0 6
2
0 3 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-3 capacity-0 capacity-1
1
0 6
2
0 4 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-3 capacity-1 capacity-2
1
0 6
2
0 4 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-3 capacity-2 capacity-3
1
0 6
2
0 4 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-3 capacity-3 capacity-4
1
0 6
2
0 4 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-4 capacity-0 capacity-1
1
0 6
2
0 5 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-4 capacity-1 capacity-2
1
0 6
2
0 5 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-4 capacity-2 capacity-3
1
0 6
2
0 5 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-4 capacity-3 capacity-4
1
0 6
2
0 5 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-5 capacity-0 capacity-1
1
0 6
2
0 6 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-5 capacity-1 capacity-2
1
0 6
2
0 6 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-5 capacity-2 capacity-3
1
0 6
2
0 6 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-5 capacity-3 capacity-4
1
0 6
2
0 6 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-6 capacity-0 capacity-1
1
0 6
2
0 9 16 6
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-6 capacity-1 capacity-2
1
0 6
2
0 9 16 6
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-6 capacity-2 capacity-3
1
0 6
2
0 9 16 6
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-15 package-6 capacity-3 capacity-4
1
0 6
2
0 9 16 6
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-1 capacity-0 capacity-1
1
0 7
2
0 2 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-1 capacity-1 capacity-2
1
0 7
2
0 2 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-1 capacity-2 capacity-3
1
0 7
2
0 2 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-1 capacity-3 capacity-4
1
0 7
2
0 2 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-2 capacity-0 capacity-1
1
0 7
2
0 3 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-2 capacity-1 capacity-2
1
0 7
2
0 3 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-2 capacity-2 capacity-3
1
0 7
2
0 3 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-2 capacity-3 capacity-4
1
0 7
2
0 3 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-3 capacity-0 capacity-1
1
0 7
2
0 4 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-3 capacity-1 capacity-2
1
0 7
2
0 4 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-3 capacity-2 capacity-3
1
0 7
2
0 4 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-3 capacity-3 capacity-4
1
0 7
2
0 4 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-4 capacity-0 capacity-1
1
0 7
2
0 5 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-4 capacity-1 capacity-2
1
0 7
2
0 5 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-4 capacity-2 capacity-3
1
0 7
2
0 5 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-4 capacity-3 capacity-4
1
0 7
2
0 5 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-5 capacity-0 capacity-1
1
0 7
2
0 6 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-5 capacity-1 capacity-2
1
0 7
2
0 6 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-5 capacity-2 capacity-3
1
0 7
2
0 6 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-5 capacity-3 capacity-4
1
0 7
2
0 6 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-6 capacity-0 capacity-1
1
0 7
2
0 9 16 7
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-6 capacity-1 capacity-2
1
0 7
2
0 9 16 7
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-6 capacity-2 capacity-3
1
0 7
2
0 9 16 7
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-2 package-6 capacity-3 capacity-4
1
0 7
2
0 9 16 7
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-1 capacity-0 capacity-1
1
0 8
2
0 2 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-1 capacity-1 capacity-2
1
0 8
2
0 2 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-1 capacity-2 capacity-3
1
0 8
2
0 2 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-1 capacity-3 capacity-4
1
0 8
2
0 2 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-2 capacity-0 capacity-1
1
0 8
2
0 3 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-2 capacity-1 capacity-2
1
0 8
2
0 3 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-2 capacity-2 capacity-3
1
0 8
2
0 3 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-2 capacity-3 capacity-4
1
0 8
2
0 3 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-3 capacity-0 capacity-1
1
0 8
2
0 4 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-3 capacity-1 capacity-2
1
0 8
2
0 4 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-3 capacity-2 capacity-3
1
0 8
2
0 4 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-3 capacity-3 capacity-4
1
0 8
2
0 4 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-4 capacity-0 capacity-1
1
0 8
2
0 5 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-4 capacity-1 capacity-2
1
0 8
2
0 5 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-4 capacity-2 capacity-3
1
0 8
2
0 5 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-4 capacity-3 capacity-4
1
0 8
2
0 5 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-5 capacity-0 capacity-1
1
0 8
2
0 6 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-5 capacity-1 capacity-2
1
0 8
2
0 6 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-5 capacity-2 capacity-3
1
0 8
2
0 6 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-5 capacity-3 capacity-4
1
0 8
2
0 6 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-6 capacity-0 capacity-1
1
0 8
2
0 9 16 8
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-6 capacity-1 capacity-2
1
0 8
2
0 9 16 8
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-6 capacity-2 capacity-3
1
0 8
2
0 9 16 8
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-3 package-6 capacity-3 capacity-4
1
0 8
2
0 9 16 8
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-1 capacity-0 capacity-1
1
0 9
2
0 2 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-1 capacity-1 capacity-2
1
0 9
2
0 2 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-1 capacity-2 capacity-3
1
0 9
2
0 2 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-1 capacity-3 capacity-4
1
0 9
2
0 2 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-2 capacity-0 capacity-1
1
0 9
2
0 3 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-2 capacity-1 capacity-2
1
0 9
2
0 3 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-2 capacity-2 capacity-3
1
0 9
2
0 3 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-2 capacity-3 capacity-4
1
0 9
2
0 3 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-3 capacity-0 capacity-1
1
0 9
2
0 4 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-3 capacity-1 capacity-2
1
0 9
2
0 4 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-3 capacity-2 capacity-3
1
0 9
2
0 4 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-3 capacity-3 capacity-4
1
0 9
2
0 4 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-4 capacity-0 capacity-1
1
0 9
2
0 5 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-4 capacity-1 capacity-2
1
0 9
2
0 5 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-4 capacity-2 capacity-3
1
0 9
2
0 5 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-4 capacity-3 capacity-4
1
0 9
2
0 5 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-5 capacity-0 capacity-1
1
0 9
2
0 6 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-5 capacity-1 capacity-2
1
0 9
2
0 6 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-5 capacity-2 capacity-3
1
0 9
2
0 6 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-5 capacity-3 capacity-4
1
0 9
2
0 6 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-6 capacity-0 capacity-1
1
0 9
2
0 9 16 9
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-6 capacity-1 capacity-2
1
0 9
2
0 9 16 9
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-6 capacity-2 capacity-3
1
0 9
2
0 9 16 9
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-4 package-6 capacity-3 capacity-4
1
0 9
2
0 9 16 9
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-1 capacity-0 capacity-1
1
0 10
2
0 2 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-1 capacity-1 capacity-2
1
0 10
2
0 2 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-1 capacity-2 capacity-3
1
0 10
2
0 2 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-1 capacity-3 capacity-4
1
0 10
2
0 2 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-2 capacity-0 capacity-1
1
0 10
2
0 3 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-2 capacity-1 capacity-2
1
0 10
2
0 3 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-2 capacity-2 capacity-3
1
0 10
2
0 3 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-2 capacity-3 capacity-4
1
0 10
2
0 3 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-3 capacity-0 capacity-1
1
0 10
2
0 4 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-3 capacity-1 capacity-2
1
0 10
2
0 4 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-3 capacity-2 capacity-3
1
0 10
2
0 4 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-3 capacity-3 capacity-4
1
0 10
2
0 4 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-4 capacity-0 capacity-1
1
0 10
2
0 5 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-4 capacity-1 capacity-2
1
0 10
2
0 5 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-4 capacity-2 capacity-3
1
0 10
2
0 5 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-4 capacity-3 capacity-4
1
0 10
2
0 5 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-5 capacity-0 capacity-1
1
0 10
2
0 6 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-5 capacity-1 capacity-2
1
0 10
2
0 6 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-5 capacity-2 capacity-3
1
0 10
2
0 6 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-5 capacity-3 capacity-4
1
0 10
2
0 6 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-6 capacity-0 capacity-1
1
0 10
2
0 9 16 10
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-6 capacity-1 capacity-2
1
0 10
2
0 9 16 10
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-6 capacity-2 capacity-3
1
0 10
2
0 9 16 10
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-5 package-6 capacity-3 capacity-4
1
0 10
2
0 9 16 10
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-1 capacity-0 capacity-1
1
0 11
2
0 2 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-1 capacity-1 capacity-2
1
0 11
2
0 2 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-1 capacity-2 capacity-3
1
0 11
2
0 2 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-1 capacity-3 capacity-4
1
0 11
2
0 2 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-2 capacity-0 capacity-1
1
0 11
2
0 3 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-2 capacity-1 capacity-2
1
0 11
2
0 3 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-2 capacity-2 capacity-3
1
0 11
2
0 3 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-2 capacity-3 capacity-4
1
0 11
2
0 3 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-3 capacity-0 capacity-1
1
0 11
2
0 4 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-3 capacity-1 capacity-2
1
0 11
2
0 4 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-3 capacity-2 capacity-3
1
0 11
2
0 4 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-3 capacity-3 capacity-4
1
0 11
2
0 4 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-4 capacity-0 capacity-1
1
0 11
2
0 5 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-4 capacity-1 capacity-2
1
0 11
2
0 5 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-4 capacity-2 capacity-3
1
0 11
2
0 5 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-4 capacity-3 capacity-4
1
0 11
2
0 5 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-5 capacity-0 capacity-1
1
0 11
2
0 6 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-5 capacity-1 capacity-2
1
0 11
2
0 6 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-5 capacity-2 capacity-3
1
0 11
2
0 6 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-5 capacity-3 capacity-4
1
0 11
2
0 6 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-6 capacity-0 capacity-1
1
0 11
2
0 9 16 11
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-6 capacity-1 capacity-2
1
0 11
2
0 9 16 11
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-6 capacity-2 capacity-3
1
0 11
2
0 9 16 11
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-6 package-6 capacity-3 capacity-4
1
0 11
2
0 9 16 11
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-1 capacity-0 capacity-1
1
0 12
2
0 2 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-1 capacity-1 capacity-2
1
0 12
2
0 2 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-1 capacity-2 capacity-3
1
0 12
2
0 2 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-1 capacity-3 capacity-4
1
0 12
2
0 2 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-2 capacity-0 capacity-1
1
0 12
2
0 3 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-2 capacity-1 capacity-2
1
0 12
2
0 3 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-2 capacity-2 capacity-3
1
0 12
2
0 3 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-2 capacity-3 capacity-4
1
0 12
2
0 3 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-3 capacity-0 capacity-1
1
0 12
2
0 4 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-3 capacity-1 capacity-2
1
0 12
2
0 4 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-3 capacity-2 capacity-3
1
0 12
2
0 4 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-3 capacity-3 capacity-4
1
0 12
2
0 4 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-4 capacity-0 capacity-1
1
0 12
2
0 5 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-4 capacity-1 capacity-2
1
0 12
2
0 5 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-4 capacity-2 capacity-3
1
0 12
2
0 5 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-4 capacity-3 capacity-4
1
0 12
2
0 5 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-5 capacity-0 capacity-1
1
0 12
2
0 6 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-5 capacity-1 capacity-2
1
0 12
2
0 6 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-5 capacity-2 capacity-3
1
0 12
2
0 6 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-5 capacity-3 capacity-4
1
0 12
2
0 6 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-6 capacity-0 capacity-1
1
0 12
2
0 9 16 12
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-6 capacity-1 capacity-2
1
0 12
2
0 9 16 12
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-6 capacity-2 capacity-3
1
0 12
2
0 9 16 12
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-7 package-6 capacity-3 capacity-4
1
0 12
2
0 9 16 12
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-1 capacity-0 capacity-1
1
0 13
2
0 2 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-1 capacity-1 capacity-2
1
0 13
2
0 2 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-1 capacity-2 capacity-3
1
0 13
2
0 2 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-1 capacity-3 capacity-4
1
0 13
2
0 2 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-2 capacity-0 capacity-1
1
0 13
2
0 3 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-2 capacity-1 capacity-2
1
0 13
2
0 3 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-2 capacity-2 capacity-3
1
0 13
2
0 3 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-2 capacity-3 capacity-4
1
0 13
2
0 3 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-3 capacity-0 capacity-1
1
0 13
2
0 4 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-3 capacity-1 capacity-2
1
0 13
2
0 4 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-3 capacity-2 capacity-3
1
0 13
2
0 4 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-3 capacity-3 capacity-4
1
0 13
2
0 4 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-4 capacity-0 capacity-1
1
0 13
2
0 5 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-4 capacity-1 capacity-2
1
0 13
2
0 5 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-4 capacity-2 capacity-3
1
0 13
2
0 5 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-4 capacity-3 capacity-4
1
0 13
2
0 5 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-5 capacity-0 capacity-1
1
0 13
2
0 6 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-5 capacity-1 capacity-2
1
0 13
2
0 6 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-5 capacity-2 capacity-3
1
0 13
2
0 6 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-5 capacity-3 capacity-4
1
0 13
2
0 6 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-6 capacity-0 capacity-1
1
0 13
2
0 9 16 13
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-6 capacity-1 capacity-2
1
0 13
2
0 9 16 13
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-6 capacity-2 capacity-3
1
0 13
2
0 9 16 13
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-8 package-6 capacity-3 capacity-4
1
0 13
2
0 9 16 13
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-1 capacity-0 capacity-1
1
0 14
2
0 2 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-1 capacity-1 capacity-2
1
0 14
2
0 2 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-1 capacity-2 capacity-3
1
0 14
2
0 2 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-1 capacity-3 capacity-4
1
0 14
2
0 2 16 14
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-2 capacity-0 capacity-1
1
0 14
2
0 3 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-2 capacity-1 capacity-2
1
0 14
2
0 3 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-2 capacity-2 capacity-3
1
0 14
2
0 3 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-2 capacity-3 capacity-4
1
0 14
2
0 3 16 14
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-3 capacity-0 capacity-1
1
0 14
2
0 4 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-3 capacity-1 capacity-2
1
0 14
2
0 4 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-3 capacity-2 capacity-3
1
0 14
2
0 4 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-3 capacity-3 capacity-4
1
0 14
2
0 4 16 14
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-4 capacity-0 capacity-1
1
0 14
2
0 5 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-4 capacity-1 capacity-2
1
0 14
2
0 5 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-4 capacity-2 capacity-3
1
0 14
2
0 5 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-4 capacity-3 capacity-4
1
0 14
2
0 5 16 14
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-5 capacity-0 capacity-1
1
0 14
2
0 6 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-5 capacity-1 capacity-2
1
0 14
2
0 6 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-5 capacity-2 capacity-3
1
0 14
2
0 6 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-5 capacity-3 capacity-4
1
0 14
2
0 6 16 14
0 8 3 4
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-6 capacity-0 capacity-1
1
0 14
2
0 9 16 14
0 8 0 1
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-6 capacity-1 capacity-2
1
0 14
2
0 9 16 14
0 8 1 2
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-6 capacity-2 capacity-3
1
0 14
2
0 9 16 14
0 8 2 3
1
end_operator
begin_operator
drop truck-2 city-loc-9 package-6 capacity-3 capacity-4
1
0 14
2
0 9 16 14
0 8 3 4
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-1 capacity-0 capacity-1
1
1 0
2
0 2 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-1 capacity-1 capacity-2
1
1 0
2
0 2 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-1 capacity-2 capacity-3
1
1 0
2
0 2 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-1 capacity-3 capacity-4
1
1 0
2
0 2 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-2 capacity-0 capacity-1
1
1 0
2
0 3 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-2 capacity-1 capacity-2
1
1 0
2
0 3 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-2 capacity-2 capacity-3
1
1 0
2
0 3 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-2 capacity-3 capacity-4
1
1 0
2
0 3 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-3 capacity-0 capacity-1
1
1 0
2
0 4 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-3 capacity-1 capacity-2
1
1 0
2
0 4 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-3 capacity-2 capacity-3
1
1 0
2
0 4 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-3 capacity-3 capacity-4
1
1 0
2
0 4 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-4 capacity-0 capacity-1
1
1 0
2
0 5 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-4 capacity-1 capacity-2
1
1 0
2
0 5 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-4 capacity-2 capacity-3
1
1 0
2
0 5 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-4 capacity-3 capacity-4
1
1 0
2
0 5 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-5 capacity-0 capacity-1
1
1 0
2
0 6 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-5 capacity-1 capacity-2
1
1 0
2
0 6 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-5 capacity-2 capacity-3
1
1 0
2
0 6 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-5 capacity-3 capacity-4
1
1 0
2
0 6 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-6 capacity-0 capacity-1
1
1 0
2
0 9 0 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-6 capacity-1 capacity-2
1
1 0
2
0 9 0 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-6 capacity-2 capacity-3
1
1 0
2
0 9 0 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-1 package-6 capacity-3 capacity-4
1
1 0
2
0 9 0 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-1 capacity-0 capacity-1
1
1 1
2
0 2 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-1 capacity-1 capacity-2
1
1 1
2
0 2 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-1 capacity-2 capacity-3
1
1 1
2
0 2 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-1 capacity-3 capacity-4
1
1 1
2
0 2 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-2 capacity-0 capacity-1
1
1 1
2
0 3 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-2 capacity-1 capacity-2
1
1 1
2
0 3 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-2 capacity-2 capacity-3
1
1 1
2
0 3 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-2 capacity-3 capacity-4
1
1 1
2
0 3 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-3 capacity-0 capacity-1
1
1 1
2
0 4 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-3 capacity-1 capacity-2
1
1 1
2
0 4 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-3 capacity-2 capacity-3
1
1 1
2
0 4 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-3 capacity-3 capacity-4
1
1 1
2
0 4 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-4 capacity-0 capacity-1
1
1 1
2
0 5 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-4 capacity-1 capacity-2
1
1 1
2
0 5 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-4 capacity-2 capacity-3
1
1 1
2
0 5 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-4 capacity-3 capacity-4
1
1 1
2
0 5 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-5 capacity-0 capacity-1
1
1 1
2
0 6 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-5 capacity-1 capacity-2
1
1 1
2
0 6 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-5 capacity-2 capacity-3
1
1 1
2
0 6 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-5 capacity-3 capacity-4
1
1 1
2
0 6 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-6 capacity-0 capacity-1
1
1 1
2
0 9 1 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-6 capacity-1 capacity-2
1
1 1
2
0 9 1 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-6 capacity-2 capacity-3
1
1 1
2
0 9 1 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-10 package-6 capacity-3 capacity-4
1
1 1
2
0 9 1 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-1 capacity-0 capacity-1
1
1 2
2
0 2 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-1 capacity-1 capacity-2
1
1 2
2
0 2 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-1 capacity-2 capacity-3
1
1 2
2
0 2 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-1 capacity-3 capacity-4
1
1 2
2
0 2 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-2 capacity-0 capacity-1
1
1 2
2
0 3 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-2 capacity-1 capacity-2
1
1 2
2
0 3 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-2 capacity-2 capacity-3
1
1 2
2
0 3 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-2 capacity-3 capacity-4
1
1 2
2
0 3 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-3 capacity-0 capacity-1
1
1 2
2
0 4 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-3 capacity-1 capacity-2
1
1 2
2
0 4 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-3 capacity-2 capacity-3
1
1 2
2
0 4 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-3 capacity-3 capacity-4
1
1 2
2
0 4 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-4 capacity-0 capacity-1
1
1 2
2
0 5 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-4 capacity-1 capacity-2
1
1 2
2
0 5 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-4 capacity-2 capacity-3
1
1 2
2
0 5 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-4 capacity-3 capacity-4
1
1 2
2
0 5 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-5 capacity-0 capacity-1
1
1 2
2
0 6 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-5 capacity-1 capacity-2
1
1 2
2
0 6 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-5 capacity-2 capacity-3
1
1 2
2
0 6 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-5 capacity-3 capacity-4
1
1 2
2
0 6 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-6 capacity-0 capacity-1
1
1 2
2
0 9 2 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-6 capacity-1 capacity-2
1
1 2
2
0 9 2 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-6 capacity-2 capacity-3
1
1 2
2
0 9 2 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-11 package-6 capacity-3 capacity-4
1
1 2
2
0 9 2 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-1 capacity-0 capacity-1
1
1 3
2
0 2 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-1 capacity-1 capacity-2
1
1 3
2
0 2 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-1 capacity-2 capacity-3
1
1 3
2
0 2 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-1 capacity-3 capacity-4
1
1 3
2
0 2 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-2 capacity-0 capacity-1
1
1 3
2
0 3 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-2 capacity-1 capacity-2
1
1 3
2
0 3 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-2 capacity-2 capacity-3
1
1 3
2
0 3 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-2 capacity-3 capacity-4
1
1 3
2
0 3 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-3 capacity-0 capacity-1
1
1 3
2
0 4 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-3 capacity-1 capacity-2
1
1 3
2
0 4 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-3 capacity-2 capacity-3
1
1 3
2
0 4 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-3 capacity-3 capacity-4
1
1 3
2
0 4 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-4 capacity-0 capacity-1
1
1 3
2
0 5 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-4 capacity-1 capacity-2
1
1 3
2
0 5 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-4 capacity-2 capacity-3
1
1 3
2
0 5 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-4 capacity-3 capacity-4
1
1 3
2
0 5 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-5 capacity-0 capacity-1
1
1 3
2
0 6 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-5 capacity-1 capacity-2
1
1 3
2
0 6 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-5 capacity-2 capacity-3
1
1 3
2
0 6 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-5 capacity-3 capacity-4
1
1 3
2
0 6 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-6 capacity-0 capacity-1
1
1 3
2
0 9 3 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-6 capacity-1 capacity-2
1
1 3
2
0 9 3 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-6 capacity-2 capacity-3
1
1 3
2
0 9 3 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-12 package-6 capacity-3 capacity-4
1
1 3
2
0 9 3 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-1 capacity-0 capacity-1
1
1 4
2
0 2 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-1 capacity-1 capacity-2
1
1 4
2
0 2 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-1 capacity-2 capacity-3
1
1 4
2
0 2 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-1 capacity-3 capacity-4
1
1 4
2
0 2 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-2 capacity-0 capacity-1
1
1 4
2
0 3 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-2 capacity-1 capacity-2
1
1 4
2
0 3 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-2 capacity-2 capacity-3
1
1 4
2
0 3 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-2 capacity-3 capacity-4
1
1 4
2
0 3 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-3 capacity-0 capacity-1
1
1 4
2
0 4 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-3 capacity-1 capacity-2
1
1 4
2
0 4 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-3 capacity-2 capacity-3
1
1 4
2
0 4 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-3 capacity-3 capacity-4
1
1 4
2
0 4 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-4 capacity-0 capacity-1
1
1 4
2
0 5 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-4 capacity-1 capacity-2
1
1 4
2
0 5 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-4 capacity-2 capacity-3
1
1 4
2
0 5 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-4 capacity-3 capacity-4
1
1 4
2
0 5 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-5 capacity-0 capacity-1
1
1 4
2
0 6 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-5 capacity-1 capacity-2
1
1 4
2
0 6 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-5 capacity-2 capacity-3
1
1 4
2
0 6 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-5 capacity-3 capacity-4
1
1 4
2
0 6 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-6 capacity-0 capacity-1
1
1 4
2
0 9 4 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-6 capacity-1 capacity-2
1
1 4
2
0 9 4 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-6 capacity-2 capacity-3
1
1 4
2
0 9 4 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-13 package-6 capacity-3 capacity-4
1
1 4
2
0 9 4 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-1 capacity-0 capacity-1
1
1 5
2
0 2 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-1 capacity-1 capacity-2
1
1 5
2
0 2 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-1 capacity-2 capacity-3
1
1 5
2
0 2 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-1 capacity-3 capacity-4
1
1 5
2
0 2 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-2 capacity-0 capacity-1
1
1 5
2
0 3 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-2 capacity-1 capacity-2
1
1 5
2
0 3 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-2 capacity-2 capacity-3
1
1 5
2
0 3 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-2 capacity-3 capacity-4
1
1 5
2
0 3 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-3 capacity-0 capacity-1
1
1 5
2
0 4 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-3 capacity-1 capacity-2
1
1 5
2
0 4 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-3 capacity-2 capacity-3
1
1 5
2
0 4 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-3 capacity-3 capacity-4
1
1 5
2
0 4 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-4 capacity-0 capacity-1
1
1 5
2
0 5 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-4 capacity-1 capacity-2
1
1 5
2
0 5 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-4 capacity-2 capacity-3
1
1 5
2
0 5 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-4 capacity-3 capacity-4
1
1 5
2
0 5 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-5 capacity-0 capacity-1
1
1 5
2
0 6 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-5 capacity-1 capacity-2
1
1 5
2
0 6 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-5 capacity-2 capacity-3
1
1 5
2
0 6 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-5 capacity-3 capacity-4
1
1 5
2
0 6 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-6 capacity-0 capacity-1
1
1 5
2
0 9 5 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-6 capacity-1 capacity-2
1
1 5
2
0 9 5 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-6 capacity-2 capacity-3
1
1 5
2
0 9 5 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-14 package-6 capacity-3 capacity-4
1
1 5
2
0 9 5 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-1 capacity-0 capacity-1
1
1 6
2
0 2 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-1 capacity-1 capacity-2
1
1 6
2
0 2 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-1 capacity-2 capacity-3
1
1 6
2
0 2 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-1 capacity-3 capacity-4
1
1 6
2
0 2 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-2 capacity-0 capacity-1
1
1 6
2
0 3 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-2 capacity-1 capacity-2
1
1 6
2
0 3 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-2 capacity-2 capacity-3
1
1 6
2
0 3 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-2 capacity-3 capacity-4
1
1 6
2
0 3 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-3 capacity-0 capacity-1
1
1 6
2
0 4 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-3 capacity-1 capacity-2
1
1 6
2
0 4 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-3 capacity-2 capacity-3
1
1 6
2
0 4 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-3 capacity-3 capacity-4
1
1 6
2
0 4 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-4 capacity-0 capacity-1
1
1 6
2
0 5 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-4 capacity-1 capacity-2
1
1 6
2
0 5 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-4 capacity-2 capacity-3
1
1 6
2
0 5 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-4 capacity-3 capacity-4
1
1 6
2
0 5 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-5 capacity-0 capacity-1
1
1 6
2
0 6 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-5 capacity-1 capacity-2
1
1 6
2
0 6 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-5 capacity-2 capacity-3
1
1 6
2
0 6 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-5 capacity-3 capacity-4
1
1 6
2
0 6 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-6 capacity-0 capacity-1
1
1 6
2
0 9 6 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-6 capacity-1 capacity-2
1
1 6
2
0 9 6 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-6 capacity-2 capacity-3
1
1 6
2
0 9 6 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-15 package-6 capacity-3 capacity-4
1
1 6
2
0 9 6 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-1 capacity-0 capacity-1
1
1 7
2
0 2 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-1 capacity-1 capacity-2
1
1 7
2
0 2 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-1 capacity-2 capacity-3
1
1 7
2
0 2 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-1 capacity-3 capacity-4
1
1 7
2
0 2 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-2 capacity-0 capacity-1
1
1 7
2
0 3 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-2 capacity-1 capacity-2
1
1 7
2
0 3 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-2 capacity-2 capacity-3
1
1 7
2
0 3 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-2 capacity-3 capacity-4
1
1 7
2
0 3 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-3 capacity-0 capacity-1
1
1 7
2
0 4 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-3 capacity-1 capacity-2
1
1 7
2
0 4 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-3 capacity-2 capacity-3
1
1 7
2
0 4 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-3 capacity-3 capacity-4
1
1 7
2
0 4 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-4 capacity-0 capacity-1
1
1 7
2
0 5 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-4 capacity-1 capacity-2
1
1 7
2
0 5 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-4 capacity-2 capacity-3
1
1 7
2
0 5 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-4 capacity-3 capacity-4
1
1 7
2
0 5 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-5 capacity-0 capacity-1
1
1 7
2
0 6 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-5 capacity-1 capacity-2
1
1 7
2
0 6 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-5 capacity-2 capacity-3
1
1 7
2
0 6 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-5 capacity-3 capacity-4
1
1 7
2
0 6 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-6 capacity-0 capacity-1
1
1 7
2
0 9 7 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-6 capacity-1 capacity-2
1
1 7
2
0 9 7 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-6 capacity-2 capacity-3
1
1 7
2
0 9 7 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-2 package-6 capacity-3 capacity-4
1
1 7
2
0 9 7 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-1 capacity-0 capacity-1
1
1 8
2
0 2 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-1 capacity-1 capacity-2
1
1 8
2
0 2 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-1 capacity-2 capacity-3
1
1 8
2
0 2 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-1 capacity-3 capacity-4
1
1 8
2
0 2 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-2 capacity-0 capacity-1
1
1 8
2
0 3 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-2 capacity-1 capacity-2
1
1 8
2
0 3 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-2 capacity-2 capacity-3
1
1 8
2
0 3 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-2 capacity-3 capacity-4
1
1 8
2
0 3 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-3 capacity-0 capacity-1
1
1 8
2
0 4 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-3 capacity-1 capacity-2
1
1 8
2
0 4 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-3 capacity-2 capacity-3
1
1 8
2
0 4 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-3 capacity-3 capacity-4
1
1 8
2
0 4 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-4 capacity-0 capacity-1
1
1 8
2
0 5 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-4 capacity-1 capacity-2
1
1 8
2
0 5 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-4 capacity-2 capacity-3
1
1 8
2
0 5 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-4 capacity-3 capacity-4
1
1 8
2
0 5 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-5 capacity-0 capacity-1
1
1 8
2
0 6 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-5 capacity-1 capacity-2
1
1 8
2
0 6 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-5 capacity-2 capacity-3
1
1 8
2
0 6 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-5 capacity-3 capacity-4
1
1 8
2
0 6 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-6 capacity-0 capacity-1
1
1 8
2
0 9 8 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-6 capacity-1 capacity-2
1
1 8
2
0 9 8 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-6 capacity-2 capacity-3
1
1 8
2
0 9 8 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-3 package-6 capacity-3 capacity-4
1
1 8
2
0 9 8 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-1 capacity-0 capacity-1
1
1 9
2
0 2 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-1 capacity-1 capacity-2
1
1 9
2
0 2 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-1 capacity-2 capacity-3
1
1 9
2
0 2 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-1 capacity-3 capacity-4
1
1 9
2
0 2 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-2 capacity-0 capacity-1
1
1 9
2
0 3 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-2 capacity-1 capacity-2
1
1 9
2
0 3 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-2 capacity-2 capacity-3
1
1 9
2
0 3 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-2 capacity-3 capacity-4
1
1 9
2
0 3 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-3 capacity-0 capacity-1
1
1 9
2
0 4 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-3 capacity-1 capacity-2
1
1 9
2
0 4 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-3 capacity-2 capacity-3
1
1 9
2
0 4 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-3 capacity-3 capacity-4
1
1 9
2
0 4 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-4 capacity-0 capacity-1
1
1 9
2
0 5 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-4 capacity-1 capacity-2
1
1 9
2
0 5 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-4 capacity-2 capacity-3
1
1 9
2
0 5 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-4 capacity-3 capacity-4
1
1 9
2
0 5 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-5 capacity-0 capacity-1
1
1 9
2
0 6 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-5 capacity-1 capacity-2
1
1 9
2
0 6 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-5 capacity-2 capacity-3
1
1 9
2
0 6 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-5 capacity-3 capacity-4
1
1 9
2
0 6 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-6 capacity-0 capacity-1
1
1 9
2
0 9 9 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-6 capacity-1 capacity-2
1
1 9
2
0 9 9 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-6 capacity-2 capacity-3
1
1 9
2
0 9 9 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-4 package-6 capacity-3 capacity-4
1
1 9
2
0 9 9 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-1 capacity-0 capacity-1
1
1 10
2
0 2 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-1 capacity-1 capacity-2
1
1 10
2
0 2 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-1 capacity-2 capacity-3
1
1 10
2
0 2 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-1 capacity-3 capacity-4
1
1 10
2
0 2 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-2 capacity-0 capacity-1
1
1 10
2
0 3 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-2 capacity-1 capacity-2
1
1 10
2
0 3 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-2 capacity-2 capacity-3
1
1 10
2
0 3 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-2 capacity-3 capacity-4
1
1 10
2
0 3 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-3 capacity-0 capacity-1
1
1 10
2
0 4 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-3 capacity-1 capacity-2
1
1 10
2
0 4 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-3 capacity-2 capacity-3
1
1 10
2
0 4 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-3 capacity-3 capacity-4
1
1 10
2
0 4 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-4 capacity-0 capacity-1
1
1 10
2
0 5 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-4 capacity-1 capacity-2
1
1 10
2
0 5 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-4 capacity-2 capacity-3
1
1 10
2
0 5 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-4 capacity-3 capacity-4
1
1 10
2
0 5 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-5 capacity-0 capacity-1
1
1 10
2
0 6 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-5 capacity-1 capacity-2
1
1 10
2
0 6 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-5 capacity-2 capacity-3
1
1 10
2
0 6 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-5 capacity-3 capacity-4
1
1 10
2
0 6 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-6 capacity-0 capacity-1
1
1 10
2
0 9 10 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-6 capacity-1 capacity-2
1
1 10
2
0 9 10 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-6 capacity-2 capacity-3
1
1 10
2
0 9 10 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-5 package-6 capacity-3 capacity-4
1
1 10
2
0 9 10 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-1 capacity-0 capacity-1
1
1 11
2
0 2 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-1 capacity-1 capacity-2
1
1 11
2
0 2 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-1 capacity-2 capacity-3
1
1 11
2
0 2 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-1 capacity-3 capacity-4
1
1 11
2
0 2 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-2 capacity-0 capacity-1
1
1 11
2
0 3 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-2 capacity-1 capacity-2
1
1 11
2
0 3 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-2 capacity-2 capacity-3
1
1 11
2
0 3 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-2 capacity-3 capacity-4
1
1 11
2
0 3 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-3 capacity-0 capacity-1
1
1 11
2
0 4 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-3 capacity-1 capacity-2
1
1 11
2
0 4 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-3 capacity-2 capacity-3
1
1 11
2
0 4 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-3 capacity-3 capacity-4
1
1 11
2
0 4 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-4 capacity-0 capacity-1
1
1 11
2
0 5 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-4 capacity-1 capacity-2
1
1 11
2
0 5 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-4 capacity-2 capacity-3
1
1 11
2
0 5 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-4 capacity-3 capacity-4
1
1 11
2
0 5 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-5 capacity-0 capacity-1
1
1 11
2
0 6 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-5 capacity-1 capacity-2
1
1 11
2
0 6 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-5 capacity-2 capacity-3
1
1 11
2
0 6 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-5 capacity-3 capacity-4
1
1 11
2
0 6 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-6 capacity-0 capacity-1
1
1 11
2
0 9 11 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-6 capacity-1 capacity-2
1
1 11
2
0 9 11 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-6 capacity-2 capacity-3
1
1 11
2
0 9 11 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-6 package-6 capacity-3 capacity-4
1
1 11
2
0 9 11 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-1 capacity-0 capacity-1
1
1 12
2
0 2 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-1 capacity-1 capacity-2
1
1 12
2
0 2 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-1 capacity-2 capacity-3
1
1 12
2
0 2 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-1 capacity-3 capacity-4
1
1 12
2
0 2 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-2 capacity-0 capacity-1
1
1 12
2
0 3 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-2 capacity-1 capacity-2
1
1 12
2
0 3 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-2 capacity-2 capacity-3
1
1 12
2
0 3 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-2 capacity-3 capacity-4
1
1 12
2
0 3 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-3 capacity-0 capacity-1
1
1 12
2
0 4 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-3 capacity-1 capacity-2
1
1 12
2
0 4 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-3 capacity-2 capacity-3
1
1 12
2
0 4 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-3 capacity-3 capacity-4
1
1 12
2
0 4 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-4 capacity-0 capacity-1
1
1 12
2
0 5 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-4 capacity-1 capacity-2
1
1 12
2
0 5 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-4 capacity-2 capacity-3
1
1 12
2
0 5 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-4 capacity-3 capacity-4
1
1 12
2
0 5 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-5 capacity-0 capacity-1
1
1 12
2
0 6 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-5 capacity-1 capacity-2
1
1 12
2
0 6 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-5 capacity-2 capacity-3
1
1 12
2
0 6 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-5 capacity-3 capacity-4
1
1 12
2
0 6 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-6 capacity-0 capacity-1
1
1 12
2
0 9 12 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-6 capacity-1 capacity-2
1
1 12
2
0 9 12 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-6 capacity-2 capacity-3
1
1 12
2
0 9 12 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-7 package-6 capacity-3 capacity-4
1
1 12
2
0 9 12 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-1 capacity-0 capacity-1
1
1 13
2
0 2 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-1 capacity-1 capacity-2
1
1 13
2
0 2 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-1 capacity-2 capacity-3
1
1 13
2
0 2 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-1 capacity-3 capacity-4
1
1 13
2
0 2 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-2 capacity-0 capacity-1
1
1 13
2
0 3 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-2 capacity-1 capacity-2
1
1 13
2
0 3 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-2 capacity-2 capacity-3
1
1 13
2
0 3 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-2 capacity-3 capacity-4
1
1 13
2
0 3 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-3 capacity-0 capacity-1
1
1 13
2
0 4 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-3 capacity-1 capacity-2
1
1 13
2
0 4 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-3 capacity-2 capacity-3
1
1 13
2
0 4 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-3 capacity-3 capacity-4
1
1 13
2
0 4 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-4 capacity-0 capacity-1
1
1 13
2
0 5 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-4 capacity-1 capacity-2
1
1 13
2
0 5 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-4 capacity-2 capacity-3
1
1 13
2
0 5 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-4 capacity-3 capacity-4
1
1 13
2
0 5 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-5 capacity-0 capacity-1
1
1 13
2
0 6 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-5 capacity-1 capacity-2
1
1 13
2
0 6 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-5 capacity-2 capacity-3
1
1 13
2
0 6 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-5 capacity-3 capacity-4
1
1 13
2
0 6 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-6 capacity-0 capacity-1
1
1 13
2
0 9 13 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-6 capacity-1 capacity-2
1
1 13
2
0 9 13 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-6 capacity-2 capacity-3
1
1 13
2
0 9 13 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-8 package-6 capacity-3 capacity-4
1
1 13
2
0 9 13 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-1 capacity-0 capacity-1
1
1 14
2
0 2 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-1 capacity-1 capacity-2
1
1 14
2
0 2 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-1 capacity-2 capacity-3
1
1 14
2
0 2 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-1 capacity-3 capacity-4
1
1 14
2
0 2 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-2 capacity-0 capacity-1
1
1 14
2
0 3 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-2 capacity-1 capacity-2
1
1 14
2
0 3 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-2 capacity-2 capacity-3
1
1 14
2
0 3 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-2 capacity-3 capacity-4
1
1 14
2
0 3 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-3 capacity-0 capacity-1
1
1 14
2
0 4 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-3 capacity-1 capacity-2
1
1 14
2
0 4 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-3 capacity-2 capacity-3
1
1 14
2
0 4 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-3 capacity-3 capacity-4
1
1 14
2
0 4 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-4 capacity-0 capacity-1
1
1 14
2
0 5 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-4 capacity-1 capacity-2
1
1 14
2
0 5 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-4 capacity-2 capacity-3
1
1 14
2
0 5 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-4 capacity-3 capacity-4
1
1 14
2
0 5 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-5 capacity-0 capacity-1
1
1 14
2
0 6 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-5 capacity-1 capacity-2
1
1 14
2
0 6 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-5 capacity-2 capacity-3
1
1 14
2
0 6 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-5 capacity-3 capacity-4
1
1 14
2
0 6 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-6 capacity-0 capacity-1
1
1 14
2
0 9 14 15
0 7 1 0
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-6 capacity-1 capacity-2
1
1 14
2
0 9 14 15
0 7 2 1
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-6 capacity-2 capacity-3
1
1 14
2
0 9 14 15
0 7 3 2
1
end_operator
begin_operator
pick-up truck-1 city-loc-9 package-6 capacity-3 capacity-4
1
1 14
2
0 9 14 15
0 7 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-1 capacity-0 capacity-1
1
0 0
2
0 2 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-1 capacity-1 capacity-2
1
0 0
2
0 2 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-1 capacity-2 capacity-3
1
0 0
2
0 2 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-1 capacity-3 capacity-4
1
0 0
2
0 2 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-2 capacity-0 capacity-1
1
0 0
2
0 3 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-2 capacity-1 capacity-2
1
0 0
2
0 3 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-2 capacity-2 capacity-3
1
0 0
2
0 3 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-2 capacity-3 capacity-4
1
0 0
2
0 3 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-3 capacity-0 capacity-1
1
0 0
2
0 4 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-3 capacity-1 capacity-2
1
0 0
2
0 4 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-3 capacity-2 capacity-3
1
0 0
2
0 4 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-3 capacity-3 capacity-4
1
0 0
2
0 4 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-4 capacity-0 capacity-1
1
0 0
2
0 5 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-4 capacity-1 capacity-2
1
0 0
2
0 5 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-4 capacity-2 capacity-3
1
0 0
2
0 5 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-4 capacity-3 capacity-4
1
0 0
2
0 5 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-5 capacity-0 capacity-1
1
0 0
2
0 6 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-5 capacity-1 capacity-2
1
0 0
2
0 6 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-5 capacity-2 capacity-3
1
0 0
2
0 6 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-5 capacity-3 capacity-4
1
0 0
2
0 6 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-6 capacity-0 capacity-1
1
0 0
2
0 9 0 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-6 capacity-1 capacity-2
1
0 0
2
0 9 0 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-6 capacity-2 capacity-3
1
0 0
2
0 9 0 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-1 package-6 capacity-3 capacity-4
1
0 0
2
0 9 0 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-1 capacity-0 capacity-1
1
0 1
2
0 2 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-1 capacity-1 capacity-2
1
0 1
2
0 2 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-1 capacity-2 capacity-3
1
0 1
2
0 2 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-1 capacity-3 capacity-4
1
0 1
2
0 2 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-2 capacity-0 capacity-1
1
0 1
2
0 3 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-2 capacity-1 capacity-2
1
0 1
2
0 3 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-2 capacity-2 capacity-3
1
0 1
2
0 3 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-2 capacity-3 capacity-4
1
0 1
2
0 3 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-3 capacity-0 capacity-1
1
0 1
2
0 4 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-3 capacity-1 capacity-2
1
0 1
2
0 4 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-3 capacity-2 capacity-3
1
0 1
2
0 4 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-3 capacity-3 capacity-4
1
0 1
2
0 4 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-4 capacity-0 capacity-1
1
0 1
2
0 5 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-4 capacity-1 capacity-2
1
0 1
2
0 5 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-4 capacity-2 capacity-3
1
0 1
2
0 5 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-4 capacity-3 capacity-4
1
0 1
2
0 5 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-5 capacity-0 capacity-1
1
0 1
2
0 6 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-5 capacity-1 capacity-2
1
0 1
2
0 6 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-5 capacity-2 capacity-3
1
0 1
2
0 6 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-5 capacity-3 capacity-4
1
0 1
2
0 6 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-6 capacity-0 capacity-1
1
0 1
2
0 9 1 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-6 capacity-1 capacity-2
1
0 1
2
0 9 1 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-6 capacity-2 capacity-3
1
0 1
2
0 9 1 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-10 package-6 capacity-3 capacity-4
1
0 1
2
0 9 1 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-1 capacity-0 capacity-1
1
0 2
2
0 2 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-1 capacity-1 capacity-2
1
0 2
2
0 2 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-1 capacity-2 capacity-3
1
0 2
2
0 2 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-1 capacity-3 capacity-4
1
0 2
2
0 2 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-2 capacity-0 capacity-1
1
0 2
2
0 3 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-2 capacity-1 capacity-2
1
0 2
2
0 3 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-2 capacity-2 capacity-3
1
0 2
2
0 3 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-2 capacity-3 capacity-4
1
0 2
2
0 3 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-3 capacity-0 capacity-1
1
0 2
2
0 4 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-3 capacity-1 capacity-2
1
0 2
2
0 4 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-3 capacity-2 capacity-3
1
0 2
2
0 4 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-3 capacity-3 capacity-4
1
0 2
2
0 4 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-4 capacity-0 capacity-1
1
0 2
2
0 5 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-4 capacity-1 capacity-2
1
0 2
2
0 5 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-4 capacity-2 capacity-3
1
0 2
2
0 5 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-4 capacity-3 capacity-4
1
0 2
2
0 5 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-5 capacity-0 capacity-1
1
0 2
2
0 6 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-5 capacity-1 capacity-2
1
0 2
2
0 6 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-5 capacity-2 capacity-3
1
0 2
2
0 6 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-5 capacity-3 capacity-4
1
0 2
2
0 6 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-6 capacity-0 capacity-1
1
0 2
2
0 9 2 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-6 capacity-1 capacity-2
1
0 2
2
0 9 2 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-6 capacity-2 capacity-3
1
0 2
2
0 9 2 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-11 package-6 capacity-3 capacity-4
1
0 2
2
0 9 2 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-1 capacity-0 capacity-1
1
0 3
2
0 2 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-1 capacity-1 capacity-2
1
0 3
2
0 2 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-1 capacity-2 capacity-3
1
0 3
2
0 2 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-1 capacity-3 capacity-4
1
0 3
2
0 2 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-2 capacity-0 capacity-1
1
0 3
2
0 3 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-2 capacity-1 capacity-2
1
0 3
2
0 3 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-2 capacity-2 capacity-3
1
0 3
2
0 3 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-2 capacity-3 capacity-4
1
0 3
2
0 3 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-3 capacity-0 capacity-1
1
0 3
2
0 4 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-3 capacity-1 capacity-2
1
0 3
2
0 4 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-3 capacity-2 capacity-3
1
0 3
2
0 4 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-3 capacity-3 capacity-4
1
0 3
2
0 4 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-4 capacity-0 capacity-1
1
0 3
2
0 5 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-4 capacity-1 capacity-2
1
0 3
2
0 5 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-4 capacity-2 capacity-3
1
0 3
2
0 5 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-4 capacity-3 capacity-4
1
0 3
2
0 5 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-5 capacity-0 capacity-1
1
0 3
2
0 6 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-5 capacity-1 capacity-2
1
0 3
2
0 6 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-5 capacity-2 capacity-3
1
0 3
2
0 6 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-5 capacity-3 capacity-4
1
0 3
2
0 6 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-6 capacity-0 capacity-1
1
0 3
2
0 9 3 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-6 capacity-1 capacity-2
1
0 3
2
0 9 3 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-6 capacity-2 capacity-3
1
0 3
2
0 9 3 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-12 package-6 capacity-3 capacity-4
1
0 3
2
0 9 3 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-1 capacity-0 capacity-1
1
0 4
2
0 2 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-1 capacity-1 capacity-2
1
0 4
2
0 2 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-1 capacity-2 capacity-3
1
0 4
2
0 2 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-1 capacity-3 capacity-4
1
0 4
2
0 2 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-2 capacity-0 capacity-1
1
0 4
2
0 3 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-2 capacity-1 capacity-2
1
0 4
2
0 3 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-2 capacity-2 capacity-3
1
0 4
2
0 3 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-2 capacity-3 capacity-4
1
0 4
2
0 3 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-3 capacity-0 capacity-1
1
0 4
2
0 4 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-3 capacity-1 capacity-2
1
0 4
2
0 4 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-3 capacity-2 capacity-3
1
0 4
2
0 4 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-3 capacity-3 capacity-4
1
0 4
2
0 4 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-4 capacity-0 capacity-1
1
0 4
2
0 5 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-4 capacity-1 capacity-2
1
0 4
2
0 5 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-4 capacity-2 capacity-3
1
0 4
2
0 5 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-4 capacity-3 capacity-4
1
0 4
2
0 5 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-5 capacity-0 capacity-1
1
0 4
2
0 6 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-5 capacity-1 capacity-2
1
0 4
2
0 6 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-5 capacity-2 capacity-3
1
0 4
2
0 6 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-5 capacity-3 capacity-4
1
0 4
2
0 6 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-6 capacity-0 capacity-1
1
0 4
2
0 9 4 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-6 capacity-1 capacity-2
1
0 4
2
0 9 4 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-6 capacity-2 capacity-3
1
0 4
2
0 9 4 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-13 package-6 capacity-3 capacity-4
1
0 4
2
0 9 4 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-1 capacity-0 capacity-1
1
0 5
2
0 2 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-1 capacity-1 capacity-2
1
0 5
2
0 2 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-1 capacity-2 capacity-3
1
0 5
2
0 2 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-1 capacity-3 capacity-4
1
0 5
2
0 2 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-2 capacity-0 capacity-1
1
0 5
2
0 3 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-2 capacity-1 capacity-2
1
0 5
2
0 3 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-2 capacity-2 capacity-3
1
0 5
2
0 3 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-2 capacity-3 capacity-4
1
0 5
2
0 3 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-3 capacity-0 capacity-1
1
0 5
2
0 4 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-3 capacity-1 capacity-2
1
0 5
2
0 4 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-3 capacity-2 capacity-3
1
0 5
2
0 4 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-3 capacity-3 capacity-4
1
0 5
2
0 4 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-4 capacity-0 capacity-1
1
0 5
2
0 5 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-4 capacity-1 capacity-2
1
0 5
2
0 5 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-4 capacity-2 capacity-3
1
0 5
2
0 5 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-4 capacity-3 capacity-4
1
0 5
2
0 5 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-5 capacity-0 capacity-1
1
0 5
2
0 6 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-5 capacity-1 capacity-2
1
0 5
2
0 6 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-5 capacity-2 capacity-3
1
0 5
2
0 6 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-5 capacity-3 capacity-4
1
0 5
2
0 6 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-6 capacity-0 capacity-1
1
0 5
2
0 9 5 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-6 capacity-1 capacity-2
1
0 5
2
0 9 5 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-6 capacity-2 capacity-3
1
0 5
2
0 9 5 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-14 package-6 capacity-3 capacity-4
1
0 5
2
0 9 5 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-1 capacity-0 capacity-1
1
0 6
2
0 2 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-1 capacity-1 capacity-2
1
0 6
2
0 2 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-1 capacity-2 capacity-3
1
0 6
2
0 2 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-1 capacity-3 capacity-4
1
0 6
2
0 2 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-2 capacity-0 capacity-1
1
0 6
2
0 3 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-2 capacity-1 capacity-2
1
0 6
2
0 3 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-2 capacity-2 capacity-3
1
0 6
2
0 3 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-2 capacity-3 capacity-4
1
0 6
2
0 3 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-3 capacity-0 capacity-1
1
0 6
2
0 4 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-3 capacity-1 capacity-2
1
0 6
2
0 4 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-3 capacity-2 capacity-3
1
0 6
2
0 4 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-3 capacity-3 capacity-4
1
0 6
2
0 4 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-4 capacity-0 capacity-1
1
0 6
2
0 5 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-4 capacity-1 capacity-2
1
0 6
2
0 5 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-4 capacity-2 capacity-3
1
0 6
2
0 5 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-4 capacity-3 capacity-4
1
0 6
2
0 5 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-5 capacity-0 capacity-1
1
0 6
2
0 6 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-5 capacity-1 capacity-2
1
0 6
2
0 6 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-5 capacity-2 capacity-3
1
0 6
2
0 6 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-5 capacity-3 capacity-4
1
0 6
2
0 6 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-6 capacity-0 capacity-1
1
0 6
2
0 9 6 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-6 capacity-1 capacity-2
1
0 6
2
0 9 6 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-6 capacity-2 capacity-3
1
0 6
2
0 9 6 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-15 package-6 capacity-3 capacity-4
1
0 6
2
0 9 6 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-1 capacity-0 capacity-1
1
0 7
2
0 2 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-1 capacity-1 capacity-2
1
0 7
2
0 2 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-1 capacity-2 capacity-3
1
0 7
2
0 2 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-1 capacity-3 capacity-4
1
0 7
2
0 2 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-2 capacity-0 capacity-1
1
0 7
2
0 3 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-2 capacity-1 capacity-2
1
0 7
2
0 3 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-2 capacity-2 capacity-3
1
0 7
2
0 3 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-2 capacity-3 capacity-4
1
0 7
2
0 3 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-3 capacity-0 capacity-1
1
0 7
2
0 4 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-3 capacity-1 capacity-2
1
0 7
2
0 4 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-3 capacity-2 capacity-3
1
0 7
2
0 4 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-3 capacity-3 capacity-4
1
0 7
2
0 4 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-4 capacity-0 capacity-1
1
0 7
2
0 5 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-4 capacity-1 capacity-2
1
0 7
2
0 5 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-4 capacity-2 capacity-3
1
0 7
2
0 5 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-4 capacity-3 capacity-4
1
0 7
2
0 5 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-5 capacity-0 capacity-1
1
0 7
2
0 6 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-5 capacity-1 capacity-2
1
0 7
2
0 6 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-5 capacity-2 capacity-3
1
0 7
2
0 6 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-5 capacity-3 capacity-4
1
0 7
2
0 6 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-6 capacity-0 capacity-1
1
0 7
2
0 9 7 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-6 capacity-1 capacity-2
1
0 7
2
0 9 7 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-6 capacity-2 capacity-3
1
0 7
2
0 9 7 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-2 package-6 capacity-3 capacity-4
1
0 7
2
0 9 7 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-1 capacity-0 capacity-1
1
0 8
2
0 2 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-1 capacity-1 capacity-2
1
0 8
2
0 2 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-1 capacity-2 capacity-3
1
0 8
2
0 2 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-1 capacity-3 capacity-4
1
0 8
2
0 2 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-2 capacity-0 capacity-1
1
0 8
2
0 3 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-2 capacity-1 capacity-2
1
0 8
2
0 3 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-2 capacity-2 capacity-3
1
0 8
2
0 3 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-2 capacity-3 capacity-4
1
0 8
2
0 3 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-3 capacity-0 capacity-1
1
0 8
2
0 4 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-3 capacity-1 capacity-2
1
0 8
2
0 4 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-3 capacity-2 capacity-3
1
0 8
2
0 4 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-3 capacity-3 capacity-4
1
0 8
2
0 4 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-4 capacity-0 capacity-1
1
0 8
2
0 5 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-4 capacity-1 capacity-2
1
0 8
2
0 5 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-4 capacity-2 capacity-3
1
0 8
2
0 5 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-4 capacity-3 capacity-4
1
0 8
2
0 5 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-5 capacity-0 capacity-1
1
0 8
2
0 6 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-5 capacity-1 capacity-2
1
0 8
2
0 6 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-5 capacity-2 capacity-3
1
0 8
2
0 6 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-5 capacity-3 capacity-4
1
0 8
2
0 6 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-6 capacity-0 capacity-1
1
0 8
2
0 9 8 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-6 capacity-1 capacity-2
1
0 8
2
0 9 8 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-6 capacity-2 capacity-3
1
0 8
2
0 9 8 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-3 package-6 capacity-3 capacity-4
1
0 8
2
0 9 8 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-1 capacity-0 capacity-1
1
0 9
2
0 2 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-1 capacity-1 capacity-2
1
0 9
2
0 2 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-1 capacity-2 capacity-3
1
0 9
2
0 2 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-1 capacity-3 capacity-4
1
0 9
2
0 2 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-2 capacity-0 capacity-1
1
0 9
2
0 3 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-2 capacity-1 capacity-2
1
0 9
2
0 3 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-2 capacity-2 capacity-3
1
0 9
2
0 3 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-2 capacity-3 capacity-4
1
0 9
2
0 3 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-3 capacity-0 capacity-1
1
0 9
2
0 4 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-3 capacity-1 capacity-2
1
0 9
2
0 4 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-3 capacity-2 capacity-3
1
0 9
2
0 4 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-3 capacity-3 capacity-4
1
0 9
2
0 4 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-4 capacity-0 capacity-1
1
0 9
2
0 5 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-4 capacity-1 capacity-2
1
0 9
2
0 5 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-4 capacity-2 capacity-3
1
0 9
2
0 5 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-4 capacity-3 capacity-4
1
0 9
2
0 5 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-5 capacity-0 capacity-1
1
0 9
2
0 6 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-5 capacity-1 capacity-2
1
0 9
2
0 6 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-5 capacity-2 capacity-3
1
0 9
2
0 6 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-5 capacity-3 capacity-4
1
0 9
2
0 6 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-6 capacity-0 capacity-1
1
0 9
2
0 9 9 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-6 capacity-1 capacity-2
1
0 9
2
0 9 9 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-6 capacity-2 capacity-3
1
0 9
2
0 9 9 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-4 package-6 capacity-3 capacity-4
1
0 9
2
0 9 9 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-1 capacity-0 capacity-1
1
0 10
2
0 2 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-1 capacity-1 capacity-2
1
0 10
2
0 2 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-1 capacity-2 capacity-3
1
0 10
2
0 2 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-1 capacity-3 capacity-4
1
0 10
2
0 2 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-2 capacity-0 capacity-1
1
0 10
2
0 3 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-2 capacity-1 capacity-2
1
0 10
2
0 3 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-2 capacity-2 capacity-3
1
0 10
2
0 3 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-2 capacity-3 capacity-4
1
0 10
2
0 3 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-3 capacity-0 capacity-1
1
0 10
2
0 4 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-3 capacity-1 capacity-2
1
0 10
2
0 4 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-3 capacity-2 capacity-3
1
0 10
2
0 4 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-3 capacity-3 capacity-4
1
0 10
2
0 4 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-4 capacity-0 capacity-1
1
0 10
2
0 5 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-4 capacity-1 capacity-2
1
0 10
2
0 5 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-4 capacity-2 capacity-3
1
0 10
2
0 5 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-4 capacity-3 capacity-4
1
0 10
2
0 5 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-5 capacity-0 capacity-1
1
0 10
2
0 6 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-5 capacity-1 capacity-2
1
0 10
2
0 6 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-5 capacity-2 capacity-3
1
0 10
2
0 6 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-5 capacity-3 capacity-4
1
0 10
2
0 6 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-6 capacity-0 capacity-1
1
0 10
2
0 9 10 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-6 capacity-1 capacity-2
1
0 10
2
0 9 10 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-6 capacity-2 capacity-3
1
0 10
2
0 9 10 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-5 package-6 capacity-3 capacity-4
1
0 10
2
0 9 10 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-1 capacity-0 capacity-1
1
0 11
2
0 2 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-1 capacity-1 capacity-2
1
0 11
2
0 2 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-1 capacity-2 capacity-3
1
0 11
2
0 2 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-1 capacity-3 capacity-4
1
0 11
2
0 2 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-2 capacity-0 capacity-1
1
0 11
2
0 3 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-2 capacity-1 capacity-2
1
0 11
2
0 3 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-2 capacity-2 capacity-3
1
0 11
2
0 3 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-2 capacity-3 capacity-4
1
0 11
2
0 3 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-3 capacity-0 capacity-1
1
0 11
2
0 4 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-3 capacity-1 capacity-2
1
0 11
2
0 4 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-3 capacity-2 capacity-3
1
0 11
2
0 4 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-3 capacity-3 capacity-4
1
0 11
2
0 4 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-4 capacity-0 capacity-1
1
0 11
2
0 5 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-4 capacity-1 capacity-2
1
0 11
2
0 5 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-4 capacity-2 capacity-3
1
0 11
2
0 5 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-4 capacity-3 capacity-4
1
0 11
2
0 5 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-5 capacity-0 capacity-1
1
0 11
2
0 6 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-5 capacity-1 capacity-2
1
0 11
2
0 6 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-5 capacity-2 capacity-3
1
0 11
2
0 6 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-5 capacity-3 capacity-4
1
0 11
2
0 6 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-6 capacity-0 capacity-1
1
0 11
2
0 9 11 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-6 capacity-1 capacity-2
1
0 11
2
0 9 11 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-6 capacity-2 capacity-3
1
0 11
2
0 9 11 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-6 package-6 capacity-3 capacity-4
1
0 11
2
0 9 11 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-1 capacity-0 capacity-1
1
0 12
2
0 2 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-1 capacity-1 capacity-2
1
0 12
2
0 2 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-1 capacity-2 capacity-3
1
0 12
2
0 2 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-1 capacity-3 capacity-4
1
0 12
2
0 2 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-2 capacity-0 capacity-1
1
0 12
2
0 3 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-2 capacity-1 capacity-2
1
0 12
2
0 3 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-2 capacity-2 capacity-3
1
0 12
2
0 3 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-2 capacity-3 capacity-4
1
0 12
2
0 3 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-3 capacity-0 capacity-1
1
0 12
2
0 4 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-3 capacity-1 capacity-2
1
0 12
2
0 4 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-3 capacity-2 capacity-3
1
0 12
2
0 4 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-3 capacity-3 capacity-4
1
0 12
2
0 4 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-4 capacity-0 capacity-1
1
0 12
2
0 5 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-4 capacity-1 capacity-2
1
0 12
2
0 5 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-4 capacity-2 capacity-3
1
0 12
2
0 5 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-4 capacity-3 capacity-4
1
0 12
2
0 5 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-5 capacity-0 capacity-1
1
0 12
2
0 6 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-5 capacity-1 capacity-2
1
0 12
2
0 6 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-5 capacity-2 capacity-3
1
0 12
2
0 6 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-5 capacity-3 capacity-4
1
0 12
2
0 6 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-6 capacity-0 capacity-1
1
0 12
2
0 9 12 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-6 capacity-1 capacity-2
1
0 12
2
0 9 12 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-6 capacity-2 capacity-3
1
0 12
2
0 9 12 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-7 package-6 capacity-3 capacity-4
1
0 12
2
0 9 12 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-1 capacity-0 capacity-1
1
0 13
2
0 2 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-1 capacity-1 capacity-2
1
0 13
2
0 2 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-1 capacity-2 capacity-3
1
0 13
2
0 2 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-1 capacity-3 capacity-4
1
0 13
2
0 2 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-2 capacity-0 capacity-1
1
0 13
2
0 3 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-2 capacity-1 capacity-2
1
0 13
2
0 3 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-2 capacity-2 capacity-3
1
0 13
2
0 3 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-2 capacity-3 capacity-4
1
0 13
2
0 3 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-3 capacity-0 capacity-1
1
0 13
2
0 4 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-3 capacity-1 capacity-2
1
0 13
2
0 4 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-3 capacity-2 capacity-3
1
0 13
2
0 4 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-3 capacity-3 capacity-4
1
0 13
2
0 4 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-4 capacity-0 capacity-1
1
0 13
2
0 5 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-4 capacity-1 capacity-2
1
0 13
2
0 5 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-4 capacity-2 capacity-3
1
0 13
2
0 5 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-4 capacity-3 capacity-4
1
0 13
2
0 5 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-5 capacity-0 capacity-1
1
0 13
2
0 6 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-5 capacity-1 capacity-2
1
0 13
2
0 6 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-5 capacity-2 capacity-3
1
0 13
2
0 6 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-5 capacity-3 capacity-4
1
0 13
2
0 6 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-6 capacity-0 capacity-1
1
0 13
2
0 9 13 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-6 capacity-1 capacity-2
1
0 13
2
0 9 13 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-6 capacity-2 capacity-3
1
0 13
2
0 9 13 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-8 package-6 capacity-3 capacity-4
1
0 13
2
0 9 13 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-1 capacity-0 capacity-1
1
0 14
2
0 2 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-1 capacity-1 capacity-2
1
0 14
2
0 2 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-1 capacity-2 capacity-3
1
0 14
2
0 2 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-1 capacity-3 capacity-4
1
0 14
2
0 2 14 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-2 capacity-0 capacity-1
1
0 14
2
0 3 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-2 capacity-1 capacity-2
1
0 14
2
0 3 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-2 capacity-2 capacity-3
1
0 14
2
0 3 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-2 capacity-3 capacity-4
1
0 14
2
0 3 14 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-3 capacity-0 capacity-1
1
0 14
2
0 4 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-3 capacity-1 capacity-2
1
0 14
2
0 4 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-3 capacity-2 capacity-3
1
0 14
2
0 4 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-3 capacity-3 capacity-4
1
0 14
2
0 4 14 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-4 capacity-0 capacity-1
1
0 14
2
0 5 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-4 capacity-1 capacity-2
1
0 14
2
0 5 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-4 capacity-2 capacity-3
1
0 14
2
0 5 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-4 capacity-3 capacity-4
1
0 14
2
0 5 14 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-5 capacity-0 capacity-1
1
0 14
2
0 6 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-5 capacity-1 capacity-2
1
0 14
2
0 6 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-5 capacity-2 capacity-3
1
0 14
2
0 6 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-5 capacity-3 capacity-4
1
0 14
2
0 6 14 16
0 8 4 3
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-6 capacity-0 capacity-1
1
0 14
2
0 9 14 16
0 8 1 0
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-6 capacity-1 capacity-2
1
0 14
2
0 9 14 16
0 8 2 1
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-6 capacity-2 capacity-3
1
0 14
2
0 9 14 16
0 8 3 2
1
end_operator
begin_operator
pick-up truck-2 city-loc-9 package-6 capacity-3 capacity-4
1
0 14
2
0 9 14 16
0 8 4 3
1
end_operator
begin_operator
reach_goal0 
6
2 4
3 8
4 7
5 13
6 9
9 6
1
0 10 -1 0
1
end_operator
0
